//! Mip levels of the canvas: sizes, sRGB-correct averages of premultiplied
//! texels, and partial regeneration inside the damage equal to a full
//! regeneration byte for byte after any sequence of changes.

use diegetic::render::mips::{MipChain, mip_level_count, mip_rect, mip_size};
use diegetic::render::upload::{linear_to_srgb, srgb_to_linear};
use diegetic::{Canvas, PixelRect};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn canvas(w: u32, h: u32, texel: impl Fn(u32, u32) -> [u8; 4]) -> Canvas {
    let mut c = Canvas::new(w, h).expect("canvas");
    let stride = c.stride();
    for y in 0..h {
        for x in 0..w {
            let at = y as usize * stride + x as usize * 4;
            c.pixels_mut()[at..at + 4].copy_from_slice(&texel(x, y));
        }
    }
    c
}

#[test]
fn a_chain_halves_down_to_one_texel() {
    assert_eq!(mip_level_count(1024, 512), 11);
    assert_eq!(mip_level_count(5, 3), 3);
    assert_eq!(mip_level_count(1, 1), 1);
    assert_eq!(mip_level_count(0, 7), 0);
    assert_eq!(mip_size(5, 3, 1), (2, 1));
    assert_eq!(mip_size(5, 3, 2), (1, 1));
    assert_eq!(mip_size(5, 3, 40), (1, 1));
    let chain = MipChain::new(&canvas(5, 3, |_, _| [9, 9, 9, 255]));
    assert_eq!(chain.level_count(), 3);
    assert!(chain.level(0).is_none(), "level 0 is the canvas");
    assert_eq!(chain.level(1).map(<[u8]>::len), Some(2 * 4));
    assert_eq!(chain.level(2).map(<[u8]>::len), Some(4));
    assert!(chain.level(3).is_none());
    // An even colour stays that colour all the way down.
    assert_eq!(chain.level(2), Some(&[9, 9, 9, 255][..]));
}

#[test]
fn averages_are_taken_in_linear_light() {
    // Black and white opaque texels average to mid grey in light (188),
    // not to the byte halfway between (128), which would look too dark.
    let checker = canvas(2, 2, |x, y| {
        if (x + y) % 2 == 0 {
            [255, 255, 255, 255]
        } else {
            [0, 0, 0, 255]
        }
    });
    let chain = MipChain::new(&checker);
    assert_eq!(chain.level(1), Some(&[188, 188, 188, 255][..]));
    assert_eq!(linear_to_srgb(0.5), 188);
}

#[test]
fn transparent_texels_add_no_colour() {
    // One opaque red texel among three transparent ones: a quarter of red's
    // light at a quarter coverage (premultiplied), no darkening from the
    // transparent texels' colour.
    let c = canvas(2, 2, |x, y| {
        if (x, y) == (0, 0) {
            [255, 0, 0, 255]
        } else {
            [0, 0, 0, 0]
        }
    });
    let chain = MipChain::new(&c);
    let quarter = linear_to_srgb(srgb_to_linear(255) / 4.0);
    assert_eq!(chain.level(1), Some(&[quarter, 0, 0, 64][..]));
}

#[test]
fn a_one_texel_change_regenerates_one_texel_a_level() {
    let mut c = canvas(1024, 1024, |x, y| {
        [(x % 256) as u8, (y % 256) as u8, 7, 255]
    });
    let mut chain = MipChain::new(&c);
    let at = 300 * c.stride() + 500 * 4;
    c.pixels_mut()[at..at + 4].copy_from_slice(&[255, 0, 0, 255]);
    let texels = chain.update(&c, &[PixelRect::new(500, 300, 1, 1)]);
    assert_eq!(texels, 10, "levels 1 to 10, one texel each");
    assert_eq!(
        mip_rect(PixelRect::new(500, 300, 1, 1), 1, 1024, 1024),
        PixelRect::new(250, 150, 1, 1)
    );
    assert_eq!(
        mip_rect(PixelRect::new(2000, 0, 5, 5), 1, 1024, 1024),
        PixelRect::new(0, 0, 0, 0)
    );
    let fresh = MipChain::new(&c);
    for level in 1..chain.level_count() {
        assert_eq!(chain.level(level), fresh.level(level), "level {level}");
    }
    // Nothing damaged, nothing regenerated.
    assert_eq!(chain.update(&c, &[]), 0);
}

#[test]
fn a_resized_canvas_rebuilds_the_chain() {
    let mut chain = MipChain::new(&canvas(8, 8, |_, _| [1, 2, 3, 255]));
    let bigger = canvas(16, 4, |_, _| [4, 5, 6, 255]);
    assert_eq!(chain.update(&bigger, &[]), 8 * 2 + 4 + 2 + 1);
    assert_eq!(chain.size(), (16, 4));
    assert_eq!(chain.level_count(), 5);
    assert_eq!(chain.level(4), Some(&[4, 5, 6, 255][..]));
}

/// One change: a rect (level-0 texels, may poke out of the canvas) filled
/// with a premultiplied colour.
fn change() -> impl Strategy<Value = (u32, u32, u32, u32, [u8; 4])> {
    (0u32..70, 0u32..50, 0u32..40, 0u32..40, any::<[u8; 4]>())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 64,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn partial_regeneration_equals_a_full_one(
        w in 1u32..67,
        h in 1u32..45,
        seed in any::<u8>(),
        changes in prop::collection::vec(change(), 1..8),
    ) {
        let mut c = canvas(w, h, |x, y| {
            let v = (x * 31 + y * 17 + u32::from(seed)) as u8;
            let a = v | 0x0f;
            [v.min(a), (v / 2).min(a), 200u8.min(a), a]
        });
        let mut chain = MipChain::new(&c);
        for (x, y, rw, rh, [r, g, b, a]) in changes {
            let rect = PixelRect::new(x, y, rw, rh);
            let inside = rect.intersect(&PixelRect::new(0, 0, w, h));
            let stride = c.stride();
            for ty in inside.y..inside.bottom() {
                for tx in inside.x..inside.right() {
                    let at = ty as usize * stride + tx as usize * 4;
                    c.pixels_mut()[at..at + 4].copy_from_slice(&[r.min(a), g.min(a), b.min(a), a]);
                }
            }
            chain.update(&c, &[rect]);
            let fresh = MipChain::new(&c);
            for level in 1..fresh.level_count() {
                prop_assert_eq!(chain.level(level), fresh.level(level), "level {}", level);
            }
        }
    }
}
