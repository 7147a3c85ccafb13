//! Clipping of lines and polygons to the plotting rectangle (all in plot space).

/// An axis-aligned rectangle `[x0, x1] × [y0, y1]` with `x0 < x1`, `y0 < y1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
}

type Pt = (f64, f64);

impl Rect {
    pub fn contains(&self, (x, y): Pt) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }
}

/// Splits a polyline at missing points (`None`) and clips it to `r`.
///
/// Returns the visible pieces, each with at least two points, in drawing order.
pub(crate) fn clip_polyline(points: &[Option<Pt>], r: &Rect) -> Vec<Vec<Pt>> {
    let mut pieces: Vec<Vec<Pt>> = Vec::new();
    let mut current: Vec<Pt> = Vec::new();
    for pair in points.windows(2) {
        let (Some(a), Some(b)) = (pair[0], pair[1]) else {
            flush(&mut pieces, &mut current);
            continue;
        };
        match clip_segment(a, b, r) {
            None => flush(&mut pieces, &mut current),
            Some((ca, cb, starts_at_a, ends_at_b)) => {
                if !(starts_at_a && current.last() == Some(&a)) {
                    flush(&mut pieces, &mut current);
                    current.push(ca);
                }
                current.push(cb);
                if !ends_at_b {
                    flush(&mut pieces, &mut current);
                }
            }
        }
    }
    flush(&mut pieces, &mut current);
    pieces
}

fn flush(pieces: &mut Vec<Vec<Pt>>, current: &mut Vec<Pt>) {
    if current.len() >= 2 {
        pieces.push(std::mem::take(current));
    } else {
        current.clear();
    }
}

/// True if any part of segment `a → b` (a point if `a == b`) lies in `r`.
pub(crate) fn segment_hits(a: Pt, b: Pt, r: &Rect) -> bool {
    clip_segment(a, b, r).is_some()
}

/// Liang–Barsky clipping of segment `a → b`: the visible part and whether it starts at `a` and
/// ends at `b` unclipped.
fn clip_segment(a: Pt, b: Pt, r: &Rect) -> Option<(Pt, Pt, bool, bool)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - r.x0), (dx, r.x1 - a.0), (-dy, a.1 - r.y0), (dy, r.y1 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    let ca = if t0 == 0.0 { a } else { at(t0) };
    let cb = if t1 == 1.0 { b } else { at(t1) };
    Some((ca, cb, t0 == 0.0, t1 == 1.0))
}

/// One side of the clipping rectangle: the half-plane `x ≥ v`, `x ≤ v`, `y ≥ v` or `y ≤ v`.
#[derive(Clone, Copy)]
enum HalfPlane {
    XMin(f64),
    XMax(f64),
    YMin(f64),
    YMax(f64),
}

impl HalfPlane {
    fn contains(self, (x, y): Pt) -> bool {
        match self {
            HalfPlane::XMin(v) => x >= v,
            HalfPlane::XMax(v) => x <= v,
            HalfPlane::YMin(v) => y >= v,
            HalfPlane::YMax(v) => y <= v,
        }
    }

    /// Where segment `a → b` (one end on each side) crosses the boundary.
    fn crossing(self, a: Pt, b: Pt) -> Pt {
        match self {
            HalfPlane::XMin(v) | HalfPlane::XMax(v) => {
                let t = (v - a.0) / (b.0 - a.0);
                (v, a.1 + t * (b.1 - a.1))
            }
            HalfPlane::YMin(v) | HalfPlane::YMax(v) => {
                let t = (v - a.1) / (b.1 - a.1);
                (a.0 + t * (b.0 - a.0), v)
            }
        }
    }
}

/// Sutherland–Hodgman clipping of a closed polygon to `r` (empty if nothing is visible).
pub(crate) fn clip_polygon(poly: &[Pt], r: &Rect) -> Vec<Pt> {
    let sides = [HalfPlane::XMin(r.x0), HalfPlane::XMax(r.x1), HalfPlane::YMin(r.y0), HalfPlane::YMax(r.y1)];
    let mut out = poly.to_vec();
    for side in sides {
        let input = std::mem::take(&mut out);
        for (i, &cur) in input.iter().enumerate() {
            let prev = input[(i + input.len() - 1) % input.len()];
            match (side.contains(prev), side.contains(cur)) {
                (true, true) => out.push(cur),
                (true, false) => out.push(side.crossing(prev, cur)),
                (false, true) => {
                    out.push(side.crossing(prev, cur));
                    out.push(cur);
                }
                (false, false) => {}
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: Rect = Rect { x0: 0.0, x1: 1.0, y0: 0.0, y1: 1.0 };

    #[test]
    fn polyline_inside_is_kept_whole() {
        let pts = [Some((0.1, 0.1)), Some((0.5, 0.9)), Some((0.9, 0.2))];
        assert_eq!(clip_polyline(&pts, &R), vec![vec![(0.1, 0.1), (0.5, 0.9), (0.9, 0.2)]]);
    }

    #[test]
    fn polyline_breaks_at_gaps_and_exits() {
        // Inside, gap, inside pair, then leaves through the top and comes back.
        let pts = [Some((0.1, 0.1)), None, Some((0.2, 0.5)), Some((0.4, 0.5)), Some((0.5, 1.5)), Some((0.6, 0.5))];
        let pieces = clip_polyline(&pts, &R);
        assert_eq!(pieces.len(), 2, "{pieces:?}");
        assert_eq!(pieces[0], vec![(0.2, 0.5), (0.4, 0.5), (0.45, 1.0)]);
        assert_eq!(pieces[1], vec![(0.55, 1.0), (0.6, 0.5)]);
        for p in pieces.iter().flatten() {
            assert!(R.contains(*p));
        }
    }

    #[test]
    fn polygon_clip_area() {
        // Square [−1, 2]² clipped to the unit square is the unit square (area 1).
        let sq = [(-1.0, -1.0), (2.0, -1.0), (2.0, 2.0), (-1.0, 2.0)];
        let c = clip_polygon(&sq, &R);
        let area: f64 = (0..c.len())
            .map(|i| {
                let (a, b) = (c[i], c[(i + 1) % c.len()]);
                a.0 * b.1 - b.0 * a.1
            })
            .sum::<f64>()
            / 2.0;
        assert!((area - 1.0).abs() < 1e-12, "{c:?}");
        assert!(clip_polygon(&[(2.0, 2.0), (3.0, 2.0), (3.0, 3.0)], &R).is_empty());
    }
}
