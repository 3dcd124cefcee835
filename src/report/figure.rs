//! Figures as files: SVG as plotters draws them, or PNG where the file
//! name says so, the SVG rendered by resvg (text in the machine's fonts).

use std::sync::atomic::{AtomicUsize, Ordering};

/// Draw a figure into `path` with `draw` (which writes an SVG file): SVG,
/// or a PNG where the path ends in `.png`.
pub fn save(path: &str, draw: impl FnOnce(&str) -> Result<(), String>) -> Result<(), String> {
    if !path.to_ascii_lowercase().ends_with(".png") {
        return draw(path);
    }
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let svg = std::env::temp_dir().join(format!(
        "nmpcc_figure_{}_{}.svg",
        std::process::id(),
        COUNT.fetch_add(1, Ordering::Relaxed)
    ));
    let svg_path = svg.to_string_lossy().to_string();
    let drawn = draw(&svg_path).and_then(|()| png_of(&svg_path, path));
    let _ = std::fs::remove_file(&svg);
    drawn
}

/// The SVG file `svg` rendered as a PNG into `png`, at its own size.
fn png_of(svg: &str, png: &str) -> Result<(), String> {
    use resvg::{tiny_skia, usvg};
    let data = std::fs::read(svg).map_err(|e| e.to_string())?;
    let mut opt = usvg::Options::default();
    let fonts = opt.fontdb_mut();
    fonts.load_system_fonts();
    // plotters writes `sans-serif`, which fontdb takes to be Arial: use
    // a sans face the machine has (no fonts at all: the PNG has no text).
    let family = [
        "DejaVu Sans",
        "Liberation Sans",
        "Arial",
        "Helvetica",
        "Noto Sans",
    ]
    .into_iter()
    .map(str::to_string)
    .find(|want| {
        fonts
            .faces()
            .any(|f| f.families.iter().any(|(n, _)| n == want))
    })
    .or_else(|| {
        let first = fonts.faces().next();
        first.and_then(|f| f.families.first().map(|(n, _)| n.clone()))
    });
    if let Some(family) = family {
        fonts.set_sans_serif_family(family);
    }
    let tree = usvg::Tree::from_data(&data, &opt).map_err(|e| e.to_string())?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or("the figure has no area to render")?;
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    let bytes = pixmap.encode_png().map_err(|e| e.to_string())?;
    std::fs::write(png, bytes).map_err(|e| e.to_string())
}
