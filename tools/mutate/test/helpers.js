'use strict';
// Shared by the mutation tool's tests: a copy of a fixture in a temporary folder, and the real
// scripts/mutate run on it as a child process.

const fs = require('fs');
const os = require('os');
const path = require('path');
const { spawn, spawnSync } = require('child_process');

const TOOL = path.resolve(__dirname, '../../../scripts/mutate');

function copyFixture(name) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), `mutate-${name}-`));
  fs.cpSync(path.join(__dirname, 'fixture', name), dir, { recursive: true });
  return dir;
}

function mutate(dir, args) {
  const r = spawnSync(process.execPath, [TOOL, ...args], { cwd: dir, encoding: 'utf8', timeout: 240000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

// The same, without waiting: several runs at once.
function mutateAsync(dir, args) {
  return new Promise((resolve) => {
    const child = spawn(process.execPath, [TOOL, ...args], { cwd: dir, stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    child.on('close', (code) => resolve({ code, stdout, stderr }));
  });
}

// Starts the tool and resolves once `file` no longer reads as `original` (a mutant is applied).
function startUntilMutated(dir, args, file, original) {
  const child = spawn(process.execPath, [TOOL, ...args], { cwd: dir, stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  const exited = new Promise((resolve) => child.on('close', (code, signal) => resolve({ code, signal, stderr })));
  const mutated = new Promise((resolve, reject) => {
    const t0 = Date.now();
    const poll = setInterval(() => {
      if (!fs.readFileSync(file).equals(original)) { clearInterval(poll); resolve(); }
      else if (Date.now() - t0 > 20000) { clearInterval(poll); reject(new Error(`no mutant applied within 20 s: ${stderr}`)); }
    }, 20);
  });
  return { child, mutated, exited };
}

// A process that exists and is not a zombie (an orphan may wait for a reaper in a container).
function alive(pid) {
  try { return !/^\d+ \(.*\) Z/.test(fs.readFileSync(`/proc/${pid}/stat`, 'utf8')); } catch (_) { return false; }
}

function tableRow(stdout, name) {
  const line = stdout.split('\n').find((l) => l.startsWith(name + ' '));
  return line ? line.trim().split(/\s{2,}/) : null;
}

function survivors(stdout) {
  const k = stdout.indexOf('Survivors (');
  if (k < 0) return [];
  return stdout.slice(k).split('\n').slice(1).filter(Boolean);
}

module.exports = { TOOL, copyFixture, mutate, mutateAsync, startUntilMutated, alive, tableRow, survivors };
