// HTTP server for the pages, the modules they share with the bridge, and three.js' ES modules, so
// the user opens one URL and module scripts load over http (they do not load from file://).
//   /             → public/index.html      /shared/*  → shared/ (parser, math, display parameters)
//   /<file>       → public/<file>          /three/*   → three/build/*, /three/addons/* → three/examples/jsm/*

import http from 'node:http';
import { createReadStream, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';

const WEB_DIR = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
const THREE_DIR = path.dirname(path.dirname(createRequire(import.meta.url).resolve('three')));

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.png': 'image/png',
  '.svg': 'image/svg+xml', '.ico': 'image/x-icon',
};

/** Maps a URL path to a file below one of the served roots, or null (also for '..' tricks). */
export function resolveUrlPath(urlPath) {
  let decoded;
  try { decoded = decodeURIComponent(urlPath); } catch { return null; }
  if (decoded.includes('\0')) return null;
  const routes = [
    ['/three/addons/', path.join(THREE_DIR, 'examples', 'jsm')],
    ['/three/', path.join(THREE_DIR, 'build')],
    ['/shared/', path.join(WEB_DIR, 'shared')],
    ['/', path.join(WEB_DIR, 'public')],
  ];
  for (const [prefix, root] of routes) {
    if (!decoded.startsWith(prefix)) continue;
    let rest = decoded.slice(prefix.length);
    if (rest === '' && prefix === '/') rest = 'index.html';
    const file = path.resolve(root, rest);
    if (file !== root && !file.startsWith(root + path.sep)) return null;
    return file;
  }
  return null;
}

/**
 * @param access     AccessPolicy: requests whose Host is not the bridge's are refused (403)
 * @param onRefused  function(text) told about each refused request
 */
export function createStaticServer({ access = null, onRefused = () => {} } = {}) {
  return http.createServer((req, res) => {
    const problem = access ? access.checkHost(req) : null;
    if (problem) {
      onRefused(`refused an HTTP request from ${req.socket.remoteAddress}: ${problem}`);
      res.writeHead(403, { 'Content-Type': 'text/plain' }).end('refused: this bridge answers only requests addressed to it (see docs/reliability.md)\n');
      return;
    }
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { Allow: 'GET, HEAD' }).end();
      return;
    }
    const urlPath = new URL(req.url, 'http://localhost').pathname;
    const file = resolveUrlPath(urlPath);
    let stat = null;
    try { stat = file ? statSync(file) : null; } catch { stat = null; }
    if (!stat || !stat.isFile()) {
      res.writeHead(404, { 'Content-Type': 'text/plain' }).end(`not found: ${urlPath}\n`);
      return;
    }
    res.writeHead(200, {
      'Content-Type': TYPES[path.extname(file)] ?? 'application/octet-stream',
      'Content-Length': stat.size,
      'Cache-Control': 'no-cache',
    });
    if (req.method === 'HEAD') { res.end(); return; }
    createReadStream(file).on('error', () => res.destroy()).pipe(res);
  });
}
