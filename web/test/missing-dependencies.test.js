// `node web/server.js` on a clone where `npm install` was not run: a message saying what to run
// and exit status 1, not a module-not-found stack trace. The bridge's files are copied to a
// temporary folder without node_modules and run there with the real node.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const WEB = fileURLToPath(new URL('../', import.meta.url));

function copyWithoutPackages() {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'vrduino-nodeps-'));
  const web = path.join(dir, 'web');
  for (const f of ['server.js', 'package.json', 'lib', 'shared', 'public']) cpSync(path.join(WEB, f), path.join(web, f), { recursive: true });
  // Node looks for packages in every parent folder's node_modules: none may hold them.
  for (let d = web; ; d = path.dirname(d)) {
    assert.ok(!existsSync(path.join(d, 'node_modules')), `${d}/node_modules exists: the test needs a folder without packages`);
    if (path.dirname(d) === d) break;
  }
  return { dir, web };
}

test('without npm install the bridge says what to run and exits 1', () => {
  const { dir, web } = copyWithoutPackages();
  try {
    for (const args of [[], ['--sim'], ['--help']]) {
      const r = spawnSync(process.execPath, ['web/server.js', ...args], { cwd: dir, encoding: 'utf8', timeout: 20000 });
      assert.equal(r.status, 1, `exit status for ${args}: ${r.status}\n${r.stderr}`);
      assert.match(r.stderr, /^server\.js: the bridge's Node\.js packages are not installed \(missing: serialport, ws, three\)\.\n/);
      assert.match(r.stderr, /Run scripts\/start\.sh \(installs what is missing, builds the virtual board, starts the bridge\),/);
      assert.match(r.stderr, /or install the packages with: \(cd web && npm install\) and run node web\/server\.js again\./);
      assert.doesNotMatch(r.stderr, /ERR_MODULE_NOT_FOUND|\n\s+at /, 'no stack trace');
      assert.equal(r.stdout, '');
    }
    // From inside web/ (the handout's `node server.js`) the paths are given from there.
    const inWeb = spawnSync(process.execPath, ['server.js'], { cwd: web, encoding: 'utf8', timeout: 20000 });
    assert.equal(inWeb.status, 1);
    assert.match(inWeb.stderr, /Run \.\.\/scripts\/start\.sh .*\nor install the packages with: \(cd \. && npm install\) and run node server\.js again/);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('with the packages installed the check stays silent', () => {
  const r = spawnSync(process.execPath, [path.join(WEB, 'server.js'), '--help'], { encoding: 'utf8', timeout: 20000 });
  assert.equal(r.status, 0, r.stderr);
  assert.match(r.stdout, /--sim/);
  assert.equal(r.stderr, '');
});
