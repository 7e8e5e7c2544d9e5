//! Panels: the data bounds of a panel (`Bounds`), the frame that maps them onto a page
//! rectangle with y up (`Frame`), and its axes with nice ticks and their labels.

use super::{line, r2, text, text_width, Anchor, Rect, FS, INK, LIGHT};
use svg::node::element::Group;

/// Data bounds of a panel.
#[derive(Clone, Copy, Debug)]
pub struct Bounds {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
}

impl Bounds {
    pub fn empty() -> Bounds {
        Bounds {
            x0: f64::INFINITY,
            x1: f64::NEG_INFINITY,
            y0: f64::INFINITY,
            y1: f64::NEG_INFINITY,
        }
    }
    pub fn include(&mut self, p: [f64; 2]) {
        if p[0].is_finite() && p[1].is_finite() {
            self.x0 = self.x0.min(p[0]);
            self.x1 = self.x1.max(p[0]);
            self.y0 = self.y0.min(p[1]);
            self.y1 = self.y1.max(p[1]);
        }
    }
    /// Grows by `frac` of the larger side on every side; gives a zero-size box a size.
    pub fn padded(mut self, frac: f64) -> Bounds {
        if !self.x0.is_finite() {
            self = Bounds {
                x0: -1.0,
                x1: 1.0,
                y0: -1.0,
                y1: 1.0,
            };
        }
        let span = (self.x1 - self.x0).max(self.y1 - self.y0);
        let span = if span > 1e-12 { span } else { 1.0 };
        let p = span * frac;
        let min_half = span * 0.05;
        let (cx, cy) = ((self.x0 + self.x1) / 2.0, (self.y0 + self.y1) / 2.0);
        let hx = ((self.x1 - self.x0) / 2.0).max(min_half) + p;
        let hy = ((self.y1 - self.y0) / 2.0).max(min_half) + p;
        Bounds {
            x0: cx - hx,
            x1: cx + hx,
            y0: cy - hy,
            y1: cy + hy,
        }
    }
}

/// A panel: a page rectangle showing a data box (y up).
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    pub r: Rect,
    pub b: Bounds,
}

impl Frame {
    /// Fits `b` into `r`; with `equal`, one data unit is as long on both axes (the data box
    /// grows on the short side, centred).
    pub fn new(r: Rect, b: Bounds, equal: bool) -> Frame {
        if !equal {
            return Frame { r, b };
        }
        let s = (r.w / (b.x1 - b.x0)).min(r.h / (b.y1 - b.y0));
        Frame::with_scale(r, [(b.x0 + b.x1) / 2.0, (b.y0 + b.y1) / 2.0], s)
    }

    /// The data point `centre` at the middle of `r`, `s` page units per data unit.
    pub fn with_scale(r: Rect, centre: [f64; 2], s: f64) -> Frame {
        let (hx, hy) = (r.w / (2.0 * s), r.h / (2.0 * s));
        Frame {
            r,
            b: Bounds {
                x0: centre[0] - hx,
                x1: centre[0] + hx,
                y0: centre[1] - hy,
                y1: centre[1] + hy,
            },
        }
    }

    pub fn map(&self, p: [f64; 2]) -> [f64; 2] {
        [
            self.r.x + (p[0] - self.b.x0) / (self.b.x1 - self.b.x0) * self.r.w,
            self.r.y + self.r.h - (p[1] - self.b.y0) / (self.b.y1 - self.b.y0) * self.r.h,
        ]
    }

    /// Page units per data unit along x.
    pub fn scale(&self) -> f64 {
        self.r.w / (self.b.x1 - self.b.x0)
    }

    /// Frame, light grid, ticks with labels, and axis labels.
    pub fn axes(&self, xlabel: &str, ylabel: &str) -> Group {
        let mut g = Group::new();
        let r = self.r;
        let xt = ticks(self.b.x0, self.b.x1, (r.w / 55.0).clamp(2.0, 8.0) as usize);
        let yt = ticks(self.b.y0, self.b.y1, (r.h / 45.0).clamp(2.0, 8.0) as usize);
        let mut grid = Group::new();
        for &t in &xt.values {
            let x = self.map([t, 0.0])[0];
            grid = grid.add(line([x, r.y], [x, r.y + r.h], LIGHT, 0.5));
        }
        for &t in &yt.values {
            let y = self.map([0.0, t])[1];
            grid = grid.add(line([r.x, y], [r.x + r.w, y], LIGHT, 0.5));
        }
        g = g.add(grid);
        let mut labels = Group::new().set("fill", INK);
        for &t in &xt.values {
            let x = self.map([t, 0.0])[0];
            g = g.add(line([x, r.y + r.h], [x, r.y + r.h + 3.0], INK, 0.6));
            labels = labels.add(text(
                x,
                r.y + r.h + 11.0,
                &tick_label(t, xt.decimals),
                7.0,
                Anchor::Middle,
            ));
        }
        for &t in &yt.values {
            let y = self.map([0.0, t])[1];
            g = g.add(line([r.x - 3.0, y], [r.x, y], INK, 0.6));
            labels = labels.add(text(
                r.x - 5.0,
                y + 2.5,
                &tick_label(t, yt.decimals),
                7.0,
                Anchor::End,
            ));
        }
        g = g.add(
            r.element()
                .set("fill", "none")
                .set("stroke", INK)
                .set("stroke-width", 0.7),
        );
        labels = labels.add(text(
            r.x + r.w / 2.0,
            r.y + r.h + 23.0,
            xlabel,
            FS,
            Anchor::Middle,
        ));
        let yw = yt
            .values
            .iter()
            .map(|&t| text_width(&tick_label(t, yt.decimals), 7.0))
            .fold(0.0, f64::max);
        let (lx, ly) = (r.x - yw - 12.0, r.y + r.h / 2.0);
        labels = labels.add(
            text(lx, ly, ylabel, FS, Anchor::Middle)
                .set("transform", format!("rotate(-90 {} {})", r2(lx), r2(ly))),
        );
        g.add(labels)
    }
}

pub struct Ticks {
    pub values: Vec<f64>,
    pub decimals: usize,
}

/// Ticks at 1, 2 or 5 × 10^e, about `target` of them, inside [lo, hi].
pub fn ticks(lo: f64, hi: f64, target: usize) -> Ticks {
    let span = hi - lo;
    if span <= 0.0 || !span.is_finite() {
        return Ticks {
            values: vec![],
            decimals: 0,
        };
    }
    let raw = span / target.max(1) as f64;
    let e = raw.log10().floor();
    let base = 10f64.powf(e);
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * base)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * base);
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let values = (first..=last).map(|i| i as f64 * step).collect();
    Ticks { values, decimals }
}

pub fn tick_label(v: f64, decimals: usize) -> String {
    let s = format!("{:.*}", decimals, v);
    let zero = s
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    if zero {
        return "0".to_string();
    }
    s.replace('-', "−")
}
