//! A parametric short-sleeved T-shirt: a front and a back panel with kimono sleeves, drawn in
//! one pattern frame seen from the front (x to the wearer's left, y up, hem at y = 0), sewn
//! along the sides, under the sleeves, along the sleeve tops and over the shoulders. The result
//! has four openings: neck, waist and two cuffs.

use super::pattern::{Opening, PanelOutline, Segment, SegmentKind};
use super::sew::{sew_panels, Garment};
use crate::Result;
use glam::DVec2;

/// Shape parameters of the T-shirt pattern (metres, radians).
#[derive(Clone, Debug, PartialEq)]
pub struct TShirtParams {
    /// Half width of the body of the shirt (hem to armpit).
    pub half_width: f64,
    /// Height of the armpit above the hem.
    pub armpit_height: f64,
    /// Neck opening half width.
    pub neck_half_width: f64,
    /// Height of the neck side point (top of the shoulder seam) above the hem.
    pub neck_height: f64,
    /// Depth of the front neckline below the neck points.
    pub front_neck_depth: f64,
    /// Depth of the back neckline.
    pub back_neck_depth: f64,
    /// Horizontal distance from the centre to the shoulder point.
    pub shoulder_x: f64,
    /// Drop of the shoulder point below the neck point.
    pub shoulder_drop: f64,
    /// Angle of the sleeves below horizontal (the neutral pose's arm angle).
    pub sleeve_angle: f64,
    /// Length of the sleeve top seam, shoulder point to cuff.
    pub sleeve_length: f64,
    /// Width of the flat sleeve at the cuff (half the cuff circumference).
    pub cuff_width: f64,
}

impl Default for TShirtParams {
    fn default() -> Self {
        TShirtParams {
            half_width: 0.26,
            armpit_height: 0.40,
            neck_half_width: 0.085,
            neck_height: 0.62,
            front_neck_depth: 0.10,
            back_neck_depth: 0.03,
            shoulder_x: 0.215,
            shoulder_drop: 0.035,
            sleeve_angle: 20f64.to_radians(),
            sleeve_length: 0.24,
            cuff_width: 0.18,
        }
    }
}

/// Mesh resolutions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TShirtPreset {
    /// About 3000 vertices, like the paper's shirt (2969 vertices).
    Paper,
    /// 600–900 vertices, for tests and the demo.
    Coarse,
}

impl TShirtPreset {
    /// Parses `paper` or `coarse`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "paper" => Some(TShirtPreset::Paper),
            "coarse" => Some(TShirtPreset::Coarse),
            _ => None,
        }
    }
    /// Target vertex count.
    pub fn target_vertices(self) -> usize {
        match self {
            TShirtPreset::Paper => 2969,
            TShirtPreset::Coarse => 750,
        }
    }
}

impl TShirtParams {
    /// The key points of the right half (x > 0) of the outline.
    fn right_points(&self) -> [DVec2; 5] {
        let a = self.sleeve_angle;
        let dir = DVec2::new(a.cos(), -a.sin());
        let down = DVec2::new(-a.sin(), -a.cos());
        let neck = DVec2::new(self.neck_half_width, self.neck_height);
        let shoulder = DVec2::new(self.shoulder_x, self.neck_height - self.shoulder_drop);
        let cuff_top = shoulder + self.sleeve_length * dir;
        let cuff_bottom = cuff_top + self.cuff_width * down;
        let armpit = DVec2::new(self.half_width, self.armpit_height);
        [armpit, cuff_bottom, cuff_top, shoulder, neck]
    }

    /// The outline of the front (`back = false`) or back panel, counter-clockwise in the front
    /// view. Both panels share every seam exactly; only the neckline differs.
    pub fn outline(&self, back: bool) -> PanelOutline {
        let [armpit, cb, ct, sh, neck] = self.right_points();
        let m = |p: DVec2| DVec2::new(-p.x, p.y);
        let hem_r = DVec2::new(self.half_width, 0.0);
        let seam = |n: &str| SegmentKind::Seam(n.to_string());
        let depth = if back {
            self.back_neck_depth
        } else {
            self.front_neck_depth
        };
        let neckline: Vec<DVec2> = (0..=64)
            .map(|k| {
                let t = std::f64::consts::PI * k as f64 / 64.0;
                DVec2::new(neck.x * t.cos(), neck.y - depth * t.sin())
            })
            .collect();
        let seg = |c: Vec<DVec2>, kind| Segment { curve: c, kind };
        // Sleeve-side names use the wearer's side: +x is the wearer's left.
        PanelOutline {
            name: if back { "back" } else { "front" }.to_string(),
            flip: back,
            segments: vec![
                seg(vec![m(hem_r), hem_r], SegmentKind::Opening(Opening::Waist)),
                seg(vec![hem_r, armpit], seam("side_left")),
                seg(vec![armpit, cb], seam("underarm_left")),
                seg(vec![cb, ct], SegmentKind::Opening(Opening::LeftCuff)),
                seg(vec![ct, sh], seam("sleeve_top_left")),
                seg(vec![sh, neck], seam("shoulder_left")),
                seg(neckline, SegmentKind::Opening(Opening::Neck)),
                seg(vec![m(neck), m(sh)], seam("shoulder_right")),
                seg(vec![m(sh), m(ct)], seam("sleeve_top_right")),
                seg(vec![m(ct), m(cb)], SegmentKind::Opening(Opening::RightCuff)),
                seg(vec![m(cb), m(armpit)], seam("underarm_right")),
                seg(vec![m(armpit), m(hem_r)], seam("side_right")),
            ],
        }
    }

    /// Sews the shirt at target edge length `h`.
    pub fn build(&self, h: f64) -> Result<Garment> {
        sew_panels(
            "tshirt",
            &[self.outline(false), self.outline(true)],
            h,
            28.0,
        )
    }

    /// Sews the shirt with about `target` vertices: the edge length is estimated from the
    /// pattern area and corrected twice by the measured count.
    pub fn build_with_vertices(&self, target: usize) -> Result<Garment> {
        let probe = self.build(0.05)?;
        let mut h = (2.0 * probe.area() / (3f64.sqrt() * target as f64)).sqrt();
        let mut g = self.build(h)?;
        for _ in 0..2 {
            h *= (g.n_vertices as f64 / target as f64).sqrt();
            g = self.build(h)?;
        }
        Ok(g)
    }
}

/// The T-shirt of a preset with the default shape.
pub fn tshirt(preset: TShirtPreset) -> Result<Garment> {
    TShirtParams::default().build_with_vertices(preset.target_vertices())
}
