'use strict';
// Nothing lost: before the first change each file gets a backup beside it (.NAME.mutate-backup,
// written to a temporary name, synced and renamed, so a crash never leaves half a backup). After
// each mutant, on an error and at exit (main.js calls disarm() on SIGINT/SIGTERM) the file is written back from the bytes
// read at the start and read again to check them. The backup is removed only when the run ends
// with the file restored; one that is left over means a crash, and --restore puts it back.

const fs = require('fs');
const path = require('path');

function backupPath(file) { return path.join(path.dirname(file), `.${path.basename(file)}.mutate-backup`); }

function writeSynced(file, bytes) {
  const fd = fs.openSync(file, 'w');
  try { fs.writeSync(fd, bytes); fs.fsyncSync(fd); } finally { fs.closeSync(fd); }
}

function leftovers(files) { return files.filter((f) => fs.existsSync(backupPath(f))); }

// --restore: each leftover backup back onto its file; returns lines to print.
function restoreLeftovers(files) {
  return files.map((f) => {
    const b = backupPath(f);
    if (!fs.existsSync(b)) return `${f}: no leftover backup (${b}); nothing to restore`;
    const bytes = fs.readFileSync(b);
    writeSynced(f, bytes);
    if (!fs.readFileSync(f).equals(bytes)) throw new Error(`${f} could not be restored from ${b}; the backup is kept`);
    fs.unlinkSync(b);
    return `${f}: restored from ${b} (${bytes.length} bytes); backup removed`;
  });
}

class Guard {
  constructor(files) {
    this.originals = new Map(files.map((f) => [f, fs.readFileSync(f)]));
    this.dirty = new Set();
    this.foreign = new Set(); // files changed by someone else during the run: not touched again
    this.armed = false;
  }

  // Writes the backups; from now on an exit (even by an exception) restores the files.
  arm() {
    for (const [f, bytes] of this.originals) {
      const b = backupPath(f);
      const tmp = `${b}.tmp-${process.pid}`;
      writeSynced(tmp, bytes);
      fs.renameSync(tmp, b);
    }
    this.armed = true;
    this.onExit = () => this.restoreAll();
    process.on('exit', this.onExit);
  }

  // Writes a mutant; refuses when the file no longer holds what the run started with (someone
  // edited it after its last mutant was put back): that file is then left as it is.
  write(file, text) {
    if (!fs.readFileSync(file).equals(this.originals.get(file))) {
      this.foreign.add(file);
      throw new Error(`${file} was changed by something else while mutants were running (it held no mutant then); stopped, and left it as it is now`);
    }
    this.dirty.add(file);
    fs.writeFileSync(file, text);
  }

  restore(file) {
    const bytes = this.originals.get(file);
    writeSynced(file, bytes);
    if (!fs.readFileSync(file).equals(bytes)) throw new Error(`${file} did not read back as it was; its backup ${backupPath(file)} is kept`);
    this.dirty.delete(file);
  }

  restoreAll() { for (const f of [...this.dirty]) this.restore(f); }

  // Restores every file, checks it byte for byte against the start, removes the backups.
  disarm() {
    if (!this.armed) return [];
    const ours = [...this.originals.keys()].filter((f) => !this.foreign.has(f));
    for (const f of ours) this.restore(f);
    for (const f of this.foreign) fs.unlinkSync(backupPath(f)); // it holds no mutant: its backup is stale
    const lines = [];
    for (const f of ours) {
      fs.unlinkSync(backupPath(f));
      lines.push(`${f} restored`);
    }
    this.armed = false;
    process.removeListener('exit', this.onExit);
    return lines;
  }
}

module.exports = { Guard, backupPath, leftovers, restoreLeftovers };
