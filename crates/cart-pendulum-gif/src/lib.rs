//! A looping-GIF encoder for the page's "Export GIF" button, kept out of the main wasm
//! module so the simulator's download stays small: the page loads this one only when the
//! user exports, inside a Web Worker.
//!
//! The animation is the report's (docs/physics.md, "The report's pictures"): a frame every 0.1 s of
//! simulated time, shown for 0.05 s each (`delay = 5` centiseconds), looping forever.
//! The scene has few colours, so every frame is mapped pixel by pixel to the nearest entry
//! of one fixed global palette (no NeuQuant): the scene's colours and the blends between
//! them that anti-aliased edges produce.
//!
//! # JS API
//!
//! ```js
//! import init, { GifEncoder, defaultPalette } from "./pkg-gif/cart_pendulum_gif.js";
//! await init();
//! const enc = new GifEncoder(640, 360);          // or new GifEncoder(w, h, paletteRgb)
//! enc.addFrame(imageData.data, 5);               // RGBA bytes, w·h·4; delay in 1/100 s
//! enc.frameCount;                                // frames added so far
//! const bytes = enc.finish();                    // Uint8Array: the whole GIF89a file
//! ```
//!
//! Bad sizes or buffers throw an `Error`; nothing here panics on caller input.
#![warn(missing_docs)]

use std::borrow::Cow;

use gif::{DisposalMethod, Frame, Repeat};
use wasm_bindgen::prelude::*;

/// The colours `cart-pendulum-wasm`'s scene draws with (its `scene.rs` constants):
/// background, track, cart fill, outline, wheels, bob, force arrow.
pub const SCENE_COLOURS: [[u8; 3]; 7] = [
    [0xff, 0xff, 0xff],
    [0x44, 0x44, 0x44],
    [0x9e, 0xc5, 0xe8],
    [0x1f, 0x2d, 0x3d],
    [0x3a, 0x3a, 0x3a],
    [0x00, 0x00, 0x00],
    [0xd9, 0x48, 0x0f],
];

/// Interior blend steps between each pair of scene colours in [`default_palette`].
const BLEND_STEPS: u16 = 8;

/// The default palette as `[r, g, b, …]`: the scene's colours, then for every pair of them
/// the 7 blends at 1/8 … 7/8, which is what anti-aliasing puts on their shared edges
/// (7 + 21 · 7 = 154 entries).
pub fn default_palette() -> Vec<u8> {
    let mut palette: Vec<u8> = SCENE_COLOURS.iter().flatten().copied().collect();
    for (i, a) in SCENE_COLOURS.iter().enumerate() {
        for b in &SCENE_COLOURS[i + 1..] {
            for step in 1..BLEND_STEPS {
                for c in 0..3 {
                    let (a, b) = (u16::from(a[c]), u16::from(b[c]));
                    let mixed =
                        (a * (BLEND_STEPS - step) + b * step + BLEND_STEPS / 2) / BLEND_STEPS;
                    // A weighted mean of two bytes is a byte.
                    palette.push(mixed as u8);
                }
            }
        }
    }
    palette
}

/// Slots of the colour → palette-index cache; a power of two.
const CACHE_SLOTS: usize = 4096;

/// Maps RGB colours to the index of the nearest palette entry (squared RGB distance),
/// remembering recent answers: a frame of the scene holds a few hundred distinct colours.
struct Quantizer {
    palette: Vec<[u8; 3]>,
    /// `(rgb | 1 << 24, index)`; the high bit marks a filled slot.
    cache: Vec<(u32, u8)>,
}

impl Quantizer {
    fn new(palette: &[u8]) -> Self {
        Quantizer {
            palette: palette
                .chunks_exact(3)
                .map(|c| [c[0], c[1], c[2]])
                .collect(),
            cache: vec![(0, 0); CACHE_SLOTS],
        }
    }

    fn index(&mut self, r: u8, g: u8, b: u8) -> u8 {
        let key = (u32::from(r) << 16 | u32::from(g) << 8 | u32::from(b)) | 1 << 24;
        let slot = (key.wrapping_mul(0x9e37_79b1) >> 20) as usize & (CACHE_SLOTS - 1);
        let (cached, index) = self.cache[slot];
        if cached == key {
            return index;
        }
        let index = self.nearest(r, g, b);
        self.cache[slot] = (key, index);
        index
    }

    fn nearest(&self, r: u8, g: u8, b: u8) -> u8 {
        let distance = |p: &[u8; 3]| {
            let d = |a: u8, b: u8| (i32::from(a) - i32::from(b)).pow(2);
            d(p[0], r) + d(p[1], g) + d(p[2], b)
        };
        let best = self
            .palette
            .iter()
            .enumerate()
            .min_by_key(|(_, p)| distance(p))
            .map_or(0, |(i, _)| i);
        // The palette has at most 256 entries (checked in `Encoder::new`).
        best as u8
    }
}

/// The encoder, usable from Rust (the tests) and wrapped for JS by [`GifEncoder`].
pub struct Encoder {
    width: u16,
    height: u16,
    quantizer: Quantizer,
    indices: Vec<u8>,
    gif: gif::Encoder<Vec<u8>>,
    frames: u32,
}

impl Encoder {
    /// Starts a looping GIF of `width × height` pixels with the global `palette`
    /// (`[r, g, b, …]`, 1 to 256 entries).
    pub fn new(width: u32, height: u32, palette: &[u8]) -> Result<Self, String> {
        let side = |name: &str, v: u32| {
            u16::try_from(v)
                .ok()
                .filter(|&v| v > 0)
                .ok_or_else(|| format!("GIF {name} must be 1 to 65535 pixels, not {v}"))
        };
        let (w, h) = (side("width", width)?, side("height", height)?);
        if palette.is_empty() || palette.len() % 3 != 0 || palette.len() > 256 * 3 {
            return Err(format!(
                "the palette must be 1 to 256 RGB triples, not {} bytes",
                palette.len()
            ));
        }
        let mut gif = gif::Encoder::new(Vec::new(), w, h, palette).map_err(|e| e.to_string())?;
        // The NETSCAPE2.0 application extension with loop count 0: repeat forever.
        gif.set_repeat(Repeat::Infinite)
            .map_err(|e| e.to_string())?;
        Ok(Encoder {
            width: w,
            height: h,
            quantizer: Quantizer::new(palette),
            indices: Vec::with_capacity(usize::from(w) * usize::from(h)),
            gif,
            frames: 0,
        })
    }

    /// Appends one frame of RGBA pixels (row-major, `width · height · 4` bytes, alpha
    /// ignored), shown for `delay_cs` hundredths of a second.
    pub fn add_frame(&mut self, rgba: &[u8], delay_cs: u16) -> Result<(), String> {
        let want = usize::from(self.width) * usize::from(self.height) * 4;
        if rgba.len() != want {
            return Err(format!(
                "a {}×{} frame is {want} RGBA bytes, not {}",
                self.width,
                self.height,
                rgba.len()
            ));
        }
        self.indices.clear();
        let q = &mut self.quantizer;
        self.indices
            .extend(rgba.chunks_exact(4).map(|p| q.index(p[0], p[1], p[2])));
        let frame = Frame {
            delay: delay_cs,
            dispose: DisposalMethod::Keep,
            width: self.width,
            height: self.height,
            buffer: Cow::Borrowed(&self.indices),
            ..Frame::default()
        };
        self.gif.write_frame(&frame).map_err(|e| e.to_string())?;
        self.frames += 1;
        Ok(())
    }

    /// Frames added so far.
    pub fn frame_count(&self) -> u32 {
        self.frames
    }

    /// Writes the trailer and returns the whole file.
    pub fn finish(self) -> Result<Vec<u8>, String> {
        self.gif.into_inner().map_err(|e| e.to_string())
    }
}

/// The JS class: `new GifEncoder(width, height, palette?)`, `addFrame`, `finish`.
#[wasm_bindgen(js_name = GifEncoder)]
pub struct GifEncoder {
    inner: Option<Encoder>,
}

fn js_error(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

#[wasm_bindgen(js_class = GifEncoder)]
impl GifEncoder {
    /// A looping GIF of `width × height` pixels; `palette` (`Uint8Array` of RGB triples)
    /// defaults to [`default_palette`].
    #[wasm_bindgen(constructor)]
    pub fn new(width: u32, height: u32, palette: Option<Vec<u8>>) -> Result<GifEncoder, JsValue> {
        let palette = palette.unwrap_or_else(default_palette);
        let inner = Encoder::new(width, height, &palette).map_err(|e| js_error(&e))?;
        Ok(GifEncoder { inner: Some(inner) })
    }

    /// Appends a frame: `rgba` as `ImageData.data` holds it, `delayCs` in 1/100 s.
    #[wasm_bindgen(js_name = addFrame)]
    pub fn add_frame(&mut self, rgba: &[u8], delay_cs: u16) -> Result<(), JsValue> {
        let inner = self.inner.as_mut().ok_or_else(|| js_error(FINISHED))?;
        inner.add_frame(rgba, delay_cs).map_err(|e| js_error(&e))
    }

    /// Frames added so far.
    #[wasm_bindgen(getter, js_name = frameCount)]
    pub fn frame_count(&self) -> u32 {
        self.inner.as_ref().map_or(0, Encoder::frame_count)
    }

    /// The finished file; the encoder cannot take frames afterwards.
    pub fn finish(&mut self) -> Result<js_sys::Uint8Array, JsValue> {
        let inner = self.inner.take().ok_or_else(|| js_error(FINISHED))?;
        let bytes = inner.finish().map_err(|e| js_error(&e))?;
        Ok(js_sys::Uint8Array::from(&bytes[..]))
    }
}

const FINISHED: &str = "this GIF is already finished";

/// The default palette (`Uint8Array` of RGB triples), for callers that extend it.
#[wasm_bindgen(js_name = defaultPalette)]
pub fn default_palette_js() -> Vec<u8> {
    default_palette()
}
