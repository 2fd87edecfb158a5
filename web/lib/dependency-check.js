// Imported first by server.js: when the Node.js packages of web/package.json are not installed
// (the handout's `node server.js` on a fresh clone, without `npm install`), say what to run and exit
// with status 1, instead of a module-not-found stack trace. The modules that need the packages are
// imported by server.js only after this check (a static import of a missing package fails before
// any code runs).

import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const WEB_DIR = path.dirname(path.dirname(fileURLToPath(import.meta.url)));

/** Names of the packages in web/package.json "dependencies" that do not resolve from web/lib/. */
export function missingDependencies() {
  const manifest = JSON.parse(readFileSync(path.join(WEB_DIR, 'package.json'), 'utf8'));
  return Object.keys(manifest.dependencies ?? {}).filter((name) => {
    try {
      import.meta.resolve(name);
      return false;
    } catch {
      return true;
    }
  });
}

const missing = missingDependencies();
if (missing.length > 0) {
  const web = path.relative(process.cwd(), WEB_DIR) || '.';
  const repo = path.relative(process.cwd(), path.dirname(WEB_DIR)) || '.';
  process.stderr.write(`server.js: the bridge's Node.js packages are not installed (missing: ${missing.join(', ')}).\n`
    + `Run ${path.join(repo, 'scripts', 'start.sh')} (installs what is missing, builds the virtual board, starts the bridge),\n`
    + `or install the packages with: (cd ${web} && npm install) and run node ${path.join(web, 'server.js')} again.\n`);
  process.exit(1);
}
