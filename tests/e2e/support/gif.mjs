// A small GIF89a reader for the tests: walks the blocks the way a decoder does and reports
// the screen size, the frames (with their Graphic Control Extension delays) and the
// NETSCAPE2.0 loop count. It does not decompress pixels: the gif crate's own tests do that.

/** Parses `bytes` (a Buffer or Uint8Array); throws on anything that is not a valid GIF. */
export function parseGif(bytes) {
  const b = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  let p = 0;
  const u8 = () => {
    if (p >= b.length) throw new Error(`GIF ends early at byte ${p}`);
    return b[p++];
  };
  const u16 = () => u8() | (u8() << 8);
  const skipSubBlocks = () => {
    for (let size = u8(); size !== 0; size = u8()) p += size;
  };
  const signature = String.fromCharCode(...b.slice(0, 6));
  if (signature !== 'GIF89a' && signature !== 'GIF87a') throw new Error(`not a GIF: ${signature}`);
  p = 6;
  const width = u16();
  const height = u16();
  const packed = u8();
  p += 2; // background colour index, pixel aspect ratio
  const globalColours = packed & 0x80 ? 2 ** ((packed & 7) + 1) : 0;
  p += 3 * globalColours;
  const frames = [];
  let loopCount = null;
  let pendingDelay = null;
  for (;;) {
    const block = u8();
    if (block === 0x3b) break; // trailer
    if (block === 0x21) {
      const label = u8();
      if (label === 0xf9) {
        const size = u8();
        if (size !== 4) throw new Error(`graphic control extension of size ${size}`);
        u8(); // flags
        pendingDelay = u16();
        u8(); // transparent index
        if (u8() !== 0) throw new Error('graphic control extension not terminated');
      } else if (label === 0xff) {
        const size = u8();
        const id = String.fromCharCode(...b.slice(p, p + size));
        p += size;
        if (id === 'NETSCAPE2.0') {
          const sub = u8();
          if (sub !== 3 || u8() !== 1) throw new Error('malformed NETSCAPE2.0 block');
          loopCount = u16();
          if (u8() !== 0) throw new Error('NETSCAPE2.0 block not terminated');
        } else {
          skipSubBlocks();
        }
      } else {
        skipSubBlocks();
      }
    } else if (block === 0x2c) {
      const left = u16();
      const top = u16();
      const w = u16();
      const h = u16();
      const flags = u8();
      if (flags & 0x80) p += 3 * 2 ** ((flags & 7) + 1);
      u8(); // LZW minimum code size
      skipSubBlocks();
      frames.push({ left, top, width: w, height: h, delay: pendingDelay });
      pendingDelay = null;
    } else {
      throw new Error(`unknown GIF block 0x${block.toString(16)} at byte ${p - 1}`);
    }
  }
  return { signature, width, height, globalColours, frames, loopCount, trailingBytes: b.length - p };
}
