// Finds a Teensy (USB id 16c0:0483, the Teensyduino "Serial" USB type) among the serial ports.
// On Linux it reads sysfs directly: serialport's list() needs `udevadm`, which minimal systems and
// containers lack (it then fails). Elsewhere, or when sysfs finds nothing, it asks serialport.

import { readdirSync, readFileSync, realpathSync, existsSync } from 'node:fs';
import path from 'node:path';

export const TEENSY_USB_ID = Object.freeze({ vendorId: '16c0', productId: '0483' });

function readId(dir, name) {
  try { return readFileSync(path.join(dir, name), 'utf8').trim().toLowerCase(); } catch { return null; }
}

/** Serial devices in sysfs whose USB device has the given id; returns ['/dev/ttyACM0', ...]. */
export function findInSysfs({ sysRoot = '/sys', devRoot = '/dev', usbId = TEENSY_USB_ID } = {}) {
  const ttyDir = path.join(sysRoot, 'class', 'tty');
  let names;
  try { names = readdirSync(ttyDir); } catch { return []; }
  const found = [];
  for (const name of names.sort()) {
    if (!/^tty(ACM|USB)\d+$/.test(name)) continue;
    let dir;
    try { dir = realpathSync(path.join(ttyDir, name, 'device')); } catch { continue; }
    // Walk up from the interface to the USB device, which carries idVendor/idProduct.
    for (let i = 0; i < 6 && dir.startsWith(sysRoot) && dir !== sysRoot; i++) {
      const vendor = readId(dir, 'idVendor');
      if (vendor !== null) {
        if (vendor === usbId.vendorId && readId(dir, 'idProduct') === usbId.productId) {
          found.push(path.join(devRoot, name));
        }
        break;
      }
      dir = path.dirname(dir);
    }
  }
  return found;
}

function hasUdevadm() {
  return (process.env.PATH ?? '').split(path.delimiter).some((d) => d && existsSync(path.join(d, 'udevadm')));
}

/** Path of the first Teensy found, or null. Never throws. */
export async function findTeensy({ sysRoot = '/sys', devRoot = '/dev' } = {}) {
  const fromSysfs = findInSysfs({ sysRoot, devRoot });
  if (fromSysfs.length > 0) return fromSysfs[0];
  if (process.platform === 'linux' && !hasUdevadm()) return null;
  try {
    const { SerialPort } = await import('serialport');
    const ports = await SerialPort.list();
    const teensy = ports.find((p) => (p.vendorId ?? '').toLowerCase() === TEENSY_USB_ID.vendorId
      && (p.productId ?? '').toLowerCase() === TEENSY_USB_ID.productId);
    return teensy ? teensy.path : null;
  } catch {
    return null;
  }
}
