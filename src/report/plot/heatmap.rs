//! Heat maps: a grid of values colour-coded over a rectangle of data space, with a colour bar.
//!
//! The grid is drawn as one embedded PNG image (8-bit indexed colour, deflate-compressed by the
//! `png` crate, base64 in a `data:` URI) stretched over the plot area without smoothing, not as
//! one SVG rectangle per cell: a 181 × 651 grid as rectangles would be ~10 MB per panel, as a
//! PNG it is tens of kB, so a figure stays small whatever the grid size. The colour scale is
//! linear from 0 (or the smallest value if negative) to the largest value, in the viridis
//! palette (perceptually uniform, readable in grey and by colour-blind readers); cells without
//! data are transparent.

use base64::Engine;

/// A colour-coded grid. Cell (ix, iy) covers an equal share of the x and y extents; row 0 is at
/// the bottom (`y.0`).
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// Left edge of the first column and right edge of the last, data units.
    pub x: (f64, f64),
    /// Bottom edge of the first row and top edge of the last, data units.
    pub y: (f64, f64),
    /// Columns.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
    /// `values[iy * nx + ix]`; NaN = no data.
    pub values: Vec<f32>,
}

/// Palette index of "no data" (transparent); colours are 1..=255.
const NO_DATA: u8 = 0;
const LEVELS: usize = 255;

impl HeatMap {
    /// An `nx × ny` grid over the extents with no data yet.
    pub fn empty(x: (f64, f64), y: (f64, f64), nx: usize, ny: usize) -> Self {
        HeatMap { x, y, nx, ny, values: vec![f32::NAN; nx * ny] }
    }

    /// Column and row of the cell holding (x, y), if inside the extents.
    pub fn cell_of(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let fx = (x - self.x.0) / (self.x.1 - self.x.0);
        let fy = (y - self.y.0) / (self.y.1 - self.y.0);
        if !(0.0..=1.0).contains(&fx) || !(0.0..=1.0).contains(&fy) {
            return None;
        }
        let ix = ((fx * self.nx as f64) as usize).min(self.nx - 1);
        let iy = ((fy * self.ny as f64) as usize).min(self.ny - 1);
        Some((ix, iy))
    }

    /// Keeps the larger of the cell's value and `v` (peaks stay visible when cells are merged).
    pub fn add_max(&mut self, x: f64, y: f64, v: f64) {
        if let Some((ix, iy)) = self.cell_of(x, y) {
            self.add_max_at(ix, iy, v);
        }
    }

    /// [`Self::add_max`] into cell (ix, iy) (from [`Self::cell_of`]).
    pub fn add_max_at(&mut self, ix: usize, iy: usize, v: f64) {
        let c = &mut self.values[iy * self.nx + ix];
        if c.is_nan() || (v as f32) > *c {
            *c = v as f32;
        }
    }

    /// Columns, then rows, without any data take the values of the nearest column (row) that
    /// has data: for axis values spaced irregularly, such as node positions along a girder,
    /// which would otherwise leave transparent stripes. A grid without data stays as it is.
    pub fn fill_empty_lines(&mut self) {
        let (nx, ny) = (self.nx, self.ny);
        fill_axis(&mut self.values, nx, ny, |ix, iy| iy * nx + ix);
        fill_axis(&mut self.values, ny, nx, |iy, ix| iy * nx + ix);
    }

    /// The colour scale: (min(0, smallest), largest) of the finite values, a unit span if flat.
    pub fn value_range(&self) -> (f64, f64) {
        let finite = self.values.iter().filter(|v| v.is_finite()).map(|&v| f64::from(v));
        let (lo, hi) = finite.fold((0.0f64, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if hi > lo { (lo, hi) } else { (lo, lo + 1.0) }
    }

    /// The grid as a PNG (top row first, as images are stored).
    pub(crate) fn png(&self) -> Result<Vec<u8>, String> {
        let (lo, hi) = self.value_range();
        let mut px = Vec::with_capacity(self.nx * self.ny);
        for iy in (0..self.ny).rev() {
            px.extend(self.values[iy * self.nx..(iy + 1) * self.nx].iter().map(|&v| level(f64::from(v), lo, hi)));
        }
        encode_png(self.nx, self.ny, &px)
    }
}

/// Along one axis of `n` lines of `m` cells each (cell `at(line, k)`): every line without data
/// copies the nearest line that has some.
fn fill_axis(values: &mut [f32], n: usize, m: usize, at: impl Fn(usize, usize) -> usize) {
    let full: Vec<usize> = (0..n).filter(|&l| (0..m).any(|k| !values[at(l, k)].is_nan())).collect();
    if full.is_empty() {
        return;
    }
    for l in 0..n {
        if full.binary_search(&l).is_ok() {
            continue;
        }
        let src = *full.iter().min_by_key(|&&f| f.abs_diff(l)).unwrap_or(&l);
        for k in 0..m {
            values[at(l, k)] = values[at(src, k)];
        }
    }
}

/// Palette index of value `v` on the scale \[lo, hi\].
fn level(v: f64, lo: f64, hi: f64) -> u8 {
    if !v.is_finite() {
        return NO_DATA;
    }
    let t = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
    1 + (t * (LEVELS - 1) as f64).round() as u8
}

/// The colour bar: one column, high values at the top.
pub(crate) fn colorbar_png() -> Result<Vec<u8>, String> {
    let px: Vec<u8> = (1..=LEVELS as u8).rev().collect();
    encode_png(1, LEVELS, &px)
}

/// Viridis at t ∈ \[0, 1\], interpolated linearly between nine published samples of the map.
pub fn viridis(t: f64) -> (u8, u8, u8) {
    const STOPS: [(f64, f64, f64); 9] = [
        (68.0, 1.0, 84.0),
        (71.0, 44.0, 122.0),
        (59.0, 81.0, 139.0),
        (44.0, 113.0, 142.0),
        (33.0, 144.0, 141.0),
        (39.0, 173.0, 129.0),
        (92.0, 200.0, 99.0),
        (170.0, 220.0, 50.0),
        (253.0, 231.0, 37.0),
    ];
    let s = t.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (s.floor() as usize).min(STOPS.len() - 2);
    let f = s - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |x: f64, y: f64| (x + f * (y - x)).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// An 8-bit indexed PNG with the heat-map palette (index 0 transparent).
fn encode_png(w: usize, h: usize, px: &[u8]) -> Result<Vec<u8>, String> {
    let mut palette = vec![255u8, 255, 255];
    for k in 0..LEVELS {
        let (r, g, b) = viridis(k as f64 / (LEVELS - 1) as f64);
        palette.extend([r, g, b]);
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w as u32, h as u32);
        enc.set_color(png::ColorType::Indexed);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_palette(palette);
        enc.set_trns(vec![0u8]);
        enc.set_compression(png::Compression::Fast);
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(px).map_err(|e| e.to_string())?;
        writer.finish().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// An SVG `<image>` element showing `png` stretched over the pixel rectangle, unsmoothed.
pub(crate) fn svg_image(png: &[u8], (x, y): (i32, i32), (w, h): (i32, i32)) -> String {
    let b64 = base64::engine::general_purpose::STANDARD.encode(png);
    format!(
        "<image x=\"{x}\" y=\"{y}\" width=\"{w}\" height=\"{h}\" preserveAspectRatio=\"none\" \
         image-rendering=\"optimizeSpeed\" style=\"image-rendering:pixelated\" \
         href=\"data:image/png;base64,{b64}\"/>"
    )
}
