//! Native tests: what the encoder writes is a GIF89a that the `gif` crate's own decoder
//! reads back with the frames, delays, loop and colours that went in.
#![cfg(not(target_arch = "wasm32"))]

use cart_pendulum_gif::{default_palette, Encoder, SCENE_COLOURS};

const W: u32 = 16;
const H: u32 = 8;

/// A frame: white, with a black square whose left edge is `shift` and one orange pixel.
fn frame(shift: u32) -> Vec<u8> {
    let mut rgba = vec![255; (W * H * 4) as usize];
    for y in 2..6 {
        for x in shift..shift + 4 {
            let i = ((y * W + x) * 4) as usize;
            rgba[i..i + 3].copy_from_slice(&[0, 0, 0]);
        }
    }
    rgba[0..3].copy_from_slice(&SCENE_COLOURS[6]);
    rgba
}

fn encode(frames: u32) -> Vec<u8> {
    let mut enc = Encoder::new(W, H, &default_palette()).unwrap();
    for i in 0..frames {
        enc.add_frame(&frame(i), 5).unwrap();
    }
    assert_eq!(enc.frame_count(), frames);
    enc.finish().unwrap()
}

#[test]
fn three_frames_decode_with_delay_5_and_the_pixels_that_went_in() {
    let bytes = encode(3);
    assert_eq!(&bytes[..6], b"GIF89a");
    assert_eq!(*bytes.last().unwrap(), 0x3b, "trailer");
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(&bytes[..]).unwrap();
    assert_eq!((decoder.width(), decoder.height()), (W as u16, H as u16));
    let mut count = 0;
    while let Some(f) = decoder.read_next_frame().unwrap() {
        assert_eq!(f.delay, 5);
        assert_eq!((f.width, f.height), (W as u16, H as u16));
        let want = frame(count);
        for (got, want) in f.buffer.chunks_exact(4).zip(want.chunks_exact(4)) {
            assert_eq!(&got[..3], &want[..3]);
        }
        count += 1;
    }
    assert_eq!(count, 3);
}

#[test]
fn loops_forever_with_a_netscape_block() {
    let bytes = encode(2);
    let at = bytes
        .windows(11)
        .position(|w| w == b"NETSCAPE2.0")
        .expect("NETSCAPE2.0 application extension");
    // 0x21 0xFF 0x0B "NETSCAPE2.0" 0x03 0x01 <loop count u16 LE> 0x00
    assert_eq!(&bytes[at - 3..at], &[0x21, 0xff, 0x0b]);
    assert_eq!(&bytes[at + 11..at + 16], &[0x03, 0x01, 0x00, 0x00, 0x00]);
    let decoder = gif::DecodeOptions::new().read_info(&bytes[..]).unwrap();
    assert_eq!(decoder.repeat(), gif::Repeat::Infinite);
}

#[test]
fn palette_holds_the_scene_colours_and_their_blends() {
    let palette = default_palette();
    assert_eq!(palette.len(), 3 * (7 + 21 * 7));
    for (i, c) in SCENE_COLOURS.iter().enumerate() {
        assert_eq!(&palette[i * 3..i * 3 + 3], c);
    }
    // An anti-aliased pixel halfway between white and black maps to a mid grey, not to either.
    let mut enc = Encoder::new(1, 1, &palette).unwrap();
    enc.add_frame(&[128, 128, 128, 255], 5).unwrap();
    let bytes = enc.finish().unwrap();
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(&bytes[..]).unwrap();
    let f = decoder.read_next_frame().unwrap().unwrap();
    assert!(
        (i32::from(f.buffer[0]) - 128).abs() <= 16,
        "{:?}",
        &f.buffer[..4]
    );
}

#[test]
fn bad_sizes_and_buffers_are_errors_not_panics() {
    assert!(Encoder::new(0, 10, &default_palette()).is_err());
    assert!(Encoder::new(70_000, 10, &default_palette()).is_err());
    assert!(Encoder::new(10, 10, &[]).is_err());
    assert!(Encoder::new(10, 10, &[1, 2]).is_err());
    assert!(Encoder::new(10, 10, &[0; 257 * 3]).is_err());
    let mut enc = Encoder::new(2, 2, &default_palette()).unwrap();
    let err = enc.add_frame(&[0; 15], 5).unwrap_err();
    assert!(err.contains("16 RGBA bytes"), "{err}");
    assert_eq!(enc.frame_count(), 0);
}
