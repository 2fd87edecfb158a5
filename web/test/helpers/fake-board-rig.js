// The page tests' rig: the fake board of helpers/ on a socat pty, the real bridge (web/server.js)
// on that pty, optionally a WebSocket tap that sees the same stream as the pages, and headless
// Chromium. stop() takes it all down in reverse order and removes the temporary folder.
import { mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { startPtyPair } from './pty-pair.js';
import { FakeBoard } from './fake-board.js';
import { startServer } from './server-process.js';
import { launchBrowser } from './browser.js';
import { connectClient } from './ws-client.js';

/**
 * @param prefix   name of the temporary folder (in os.tmpdir())
 * @param board    FakeBoard options besides the pty path (e.g. {rateHz: 100, mode: 0})
 * @param viewport {width, height} of the browser's pages
 * @param tap      also connect a WebSocket client
 */
export async function startFakeBoardRig({ prefix, board: boardOptions, viewport, tap: withTap = false }) {
  const rig = { dir: mkdtempSync(path.join(os.tmpdir(), prefix)) };
  rig.stop = async () => {
    await rig.tap?.close();
    await rig.browser?.close();
    await rig.server?.stop();
    await rig.board?.stop();
    await rig.pty?.stop();
    rmSync(rig.dir, { recursive: true, force: true });
  };
  rig.pty = await startPtyPair(rig.dir);
  rig.board = new FakeBoard({ path: rig.pty.boardPath, ...boardOptions });
  await rig.board.open();
  rig.board.start();
  rig.server = await startServer(['--port', rig.pty.hostPath]);
  if (withTap) rig.tap = await connectClient(rig.server.wsUrl);
  rig.browser = await launchBrowser(viewport);
  return rig;
}
