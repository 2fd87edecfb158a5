// A linked pair of pseudo-terminals made by socat: the "board" end and the "host" end, as symlinks
// in a directory. Stopping socat closes both ends, which is what unplugging a board looks like.
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import path from 'node:path';

export async function startPtyPair(dir, { boardName = 'board', hostName = 'host', timeoutMs = 5000 } = {}) {
  const boardPath = path.join(dir, boardName);
  const hostPath = path.join(dir, hostName);
  const child = spawn('socat', ['-d', '-d', `pty,raw,echo=0,link=${boardPath}`, `pty,raw,echo=0,link=${hostPath}`],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  const deadline = Date.now() + timeoutMs;
  while (!(existsSync(boardPath) && existsSync(hostPath))) {
    if (child.exitCode !== null || Date.now() > deadline) {
      child.kill();
      throw new Error(`socat did not create the pty pair: ${stderr}`);
    }
    await new Promise((r) => setTimeout(r, 20));
  }
  const exited = new Promise((resolve) => child.on('exit', resolve));
  return {
    boardPath,
    hostPath,
    async stop() {
      if (child.exitCode === null) child.kill('SIGTERM');
      await exited;
    },
  };
}
