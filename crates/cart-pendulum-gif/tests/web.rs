//! The JS class in a real browser: a three-frame GIF with the loop block and delay 5.
#![cfg(target_arch = "wasm32")]

use cart_pendulum_gif::{default_palette, GifEncoder};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn encodes_three_frames_as_a_looping_gif89a() {
    let mut enc = GifEncoder::new(4, 2, None).unwrap();
    for shade in [0u8, 128, 255] {
        enc.add_frame(&[shade; 4 * 2 * 4], 5).unwrap();
    }
    assert_eq!(enc.frame_count(), 3);
    let bytes = enc.finish().unwrap().to_vec();
    assert_eq!(&bytes[..6], b"GIF89a");
    assert!(bytes.windows(11).any(|w| w == b"NETSCAPE2.0"));
    // Graphic Control Extensions: 0x21 0xF9 0x04 <flags> <delay u16 LE> …
    let delays: Vec<u16> = bytes
        .windows(6)
        .filter(|w| w[0] == 0x21 && w[1] == 0xf9 && w[2] == 0x04)
        .map(|w| u16::from_le_bytes([w[4], w[5]]))
        .collect();
    assert_eq!(delays, [5, 5, 5]);
    let mut decoder = gif::DecodeOptions::new().read_info(&bytes[..]).unwrap();
    let mut frames = 0;
    while decoder.read_next_frame().unwrap().is_some() {
        frames += 1;
    }
    assert_eq!(frames, 3);
    // Finished means finished: a second finish or a late frame is an Error, not a trap.
    assert!(enc.finish().is_err());
    assert!(enc.add_frame(&[0; 32], 5).is_err());
}

#[wasm_bindgen_test]
fn a_wrong_buffer_is_an_error() {
    let mut enc = GifEncoder::new(4, 2, Some(default_palette())).unwrap();
    assert!(enc.add_frame(&[0; 7], 5).is_err());
    assert!(GifEncoder::new(0, 2, None).is_err());
}
