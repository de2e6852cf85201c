//! Golden-image comparison shared by the golden tests.
//!
//! Bless (re-write the reference PNGs in `tests/golden/`) with
//! `DIEGETIC_BLESS=1 cargo test --workspace`. A mismatch fails and writes
//! `<name>.actual.png` and `<name>.diff.png` (differing texels in red) under
//! `target/golden/`.

use diegetic::render::Canvas;

fn straight_rgba(canvas: &Canvas) -> Vec<u8> {
    let mut px = canvas.pixels().to_vec();
    diegetic::render::upload::unpremultiply(&mut px);
    px
}

fn decode(path: &std::path::Path) -> Option<(u32, u32, Vec<u8>)> {
    let file = std::fs::File::open(path).ok()?;
    let mut reader = png::Decoder::new(file).read_info().ok()?;
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).ok()?;
    if info.color_type != png::ColorType::Rgba || info.bit_depth != png::BitDepth::Eight {
        return None;
    }
    buf.truncate(info.buffer_size());
    Some((info.width, info.height, buf))
}

pub fn check_golden(name: &str, canvas: &Canvas) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let golden = root.join("tests/golden").join(format!("{name}.png"));
    if std::env::var_os("DIEGETIC_BLESS").is_some() {
        canvas.save_png(&golden).expect("write golden");
        return;
    }
    let actual = straight_rgba(canvas);
    let expected = decode(&golden);
    let same = matches!(&expected, Some((w, h, px)) if *w == canvas.width() && *h == canvas.height() && *px == actual);
    if same {
        return;
    }
    let out = root.join("target/golden");
    std::fs::create_dir_all(&out).expect("mkdir target/golden");
    canvas
        .save_png(out.join(format!("{name}.actual.png")))
        .expect("write actual");
    let mut diff = Canvas::new(canvas.width(), canvas.height()).expect("diff canvas");
    let (w, h) = (canvas.width(), canvas.height());
    let mut differing = 0;
    {
        let d = diff.pixels_mut();
        for i in 0..(w * h) as usize {
            let a = actual.get(i * 4..i * 4 + 4);
            let e = expected
                .as_ref()
                .and_then(|(_, _, px)| px.get(i * 4..i * 4 + 4));
            let px = if a == e {
                let g = a.map_or(0, |a| a[0] / 4 + a[1] / 4 + a[2] / 4);
                [g / 2, g / 2, g / 2, 255]
            } else {
                differing += 1;
                [255, 0, 0, 255]
            };
            d[i * 4..i * 4 + 4].copy_from_slice(&px);
        }
    }
    diff.save_png(out.join(format!("{name}.diff.png")))
        .expect("write diff");
    panic!(
        "golden {name} differs ({differing} texels; missing golden: {}); see target/golden/. \
         Bless with DIEGETIC_BLESS=1 cargo test --workspace",
        expected.is_none()
    );
}
