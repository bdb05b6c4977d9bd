//! The articulated skeleton and its poses.
//!
//! Joint `j`'s world transform is `T_j = T_parent · Translate(offset_j) · R_rest,j · Π_k R(a_k, θ_k)`
//! over its degrees of freedom `k` in order. The pelvis is the fixed root. The neutral pose is
//! θ = 0, with the arms 20° below horizontal (matching the T-shirt's sleeves).
//!
//! Coordinates: metres, y up, the body facing +z, its left arm along +x.
//!
//! | # | joint | dof | local axis | range (rad) | positive means |
//! |---|---|---|---|---|---|
//! | 0 | spine | flex | x | −0.30 … 0.50 | bend forward |
//! | 1 | spine | lateral | z | −0.30 … 0.30 | lean to the body's right |
//! | 2 | spine | twist | y | −0.50 … 0.50 | turn to the left |
//! | 3 | chest | flex | x | −0.20 … 0.30 | bend forward |
//! | 4 | chest | lateral | z | −0.20 … 0.20 | lean right |
//! | 5 | chest | twist | y | −0.30 … 0.30 | turn left |
//! | 6 | neck | flex | x | −0.40 … 0.50 | nod forward |
//! | 7 | neck | twist | y | −0.60 … 0.60 | look left |
//! | 8 | left clavicle | elevation | z | −0.10 … 0.30 | shrug up |
//! | 9 | left clavicle | protraction | −y | −0.20 … 0.20 | shoulder forward |
//! | 10 | left shoulder | abduction | z | −0.90 … 1.40 | raise the arm sideways |
//! | 11 | left shoulder | flexion | −y | −0.80 … 1.50 | swing the arm forward |
//! | 12 | left shoulder | twist | x | −1.00 … 1.00 | rotate about the arm |
//! | 13 | left elbow | flex | −y | 0 … 2.20 | bend the forearm forward |
//! | 14–19 | right side | as 8–13, mirrored | | same ranges | same meaning |

use crate::{BodyError, Result};
use glam::{DAffine3, DQuat, DVec3};

/// One rotational degree of freedom.
#[derive(Clone, Debug)]
pub struct Dof {
    /// Name, e.g. `l_shoulder.abduction`.
    pub name: String,
    /// Rotation axis in the joint frame.
    pub axis: DVec3,
    /// Lower limit (radians).
    pub min: f64,
    /// Upper limit (radians).
    pub max: f64,
}

/// A joint of the skeleton.
#[derive(Clone, Debug)]
pub struct Joint {
    /// Name.
    pub name: String,
    /// Parent joint (None for the root).
    pub parent: Option<usize>,
    /// Translation from the parent joint, in the parent's frame.
    pub offset: DVec3,
    /// Fixed rotation applied before the degrees of freedom.
    pub rest: DQuat,
    /// Indices into [`Skeleton::dofs`].
    pub dofs: Vec<usize>,
}

/// A skeleton: joints in topological order and their degrees of freedom.
#[derive(Clone, Debug)]
pub struct Skeleton {
    /// Joints; parents come before children.
    pub joints: Vec<Joint>,
    /// All degrees of freedom; the pose vector θ follows this order.
    pub dofs: Vec<Dof>,
}

/// A pose: one angle per degree of freedom (radians).
#[derive(Clone, Debug, PartialEq)]
pub struct Pose(pub Vec<f64>);

impl Pose {
    /// The neutral pose θ = 0.
    pub fn neutral(s: &Skeleton) -> Pose {
        Pose(vec![0.0; s.dofs.len()])
    }
}

/// The upper-body skeleton's torso joints, whose surface the pose sampler keeps elbows and
/// wrists out of.
pub const TORSO: [&str; 3] = ["pelvis", "spine", "chest"];

/// Where the joints of the upper-body skeleton sit and how its arms hang in one body: the
/// degrees of freedom, their names, order and ranges are those of the module table for every
/// body; only this geometry differs.
#[derive(Clone, Debug)]
pub struct UpperBodyGeometry {
    /// World position of the pelvis (the fixed root).
    pub pelvis: DVec3,
    /// Offsets of the spine from the pelvis, the chest from the spine, the neck from the chest.
    pub trunk: [DVec3; 3],
    /// Offsets of the clavicle from the chest, the shoulder from the clavicle, the elbow from
    /// the shoulder and the wrist from the elbow, for the left (`[0]`) and right (`[1]`) arm.
    pub arms: [[DVec3; 4]; 2],
    /// Fixed rotation of the left shoulder about z before its degrees of freedom (radians;
    /// positive raises the arm; mirrored for the right).
    pub shoulder_rest: f64,
    /// The left shoulder's twist axis (unit, in its frame; mirrored for the right).
    pub twist_axis: DVec3,
    /// The left elbow's flexion axis (unit, in its frame; mirrored for the right).
    pub elbow_axis: DVec3,
    /// The elbow's flexion range (radians).
    pub elbow_range: (f64, f64),
}

impl UpperBodyGeometry {
    /// The procedural body's: arms straight along ±x from the shoulders, lowered 20°.
    pub fn procedural() -> UpperBodyGeometry {
        let mirror = |v: DVec3| DVec3::new(-v.x, v.y, v.z);
        let left = [
            DVec3::new(0.02, 0.16, 0.0),
            DVec3::new(0.17, 0.0, 0.0),
            DVec3::new(0.28, 0.0, 0.0),
            DVec3::new(0.25, 0.0, 0.0),
        ];
        UpperBodyGeometry {
            pelvis: DVec3::new(0.0, 1.0, 0.0),
            trunk: [
                DVec3::new(0.0, 0.08, 0.0),
                DVec3::new(0.0, 0.20, 0.0),
                DVec3::new(0.0, 0.22, 0.0),
            ],
            arms: [left, left.map(mirror)],
            shoulder_rest: -20f64.to_radians(),
            twist_axis: DVec3::X,
            elbow_axis: -DVec3::Y,
            elbow_range: (0.0, 2.2),
        }
    }
}

impl Skeleton {
    /// The built-in upper-body skeleton of the procedural body (20 degrees of freedom; see the
    /// module table).
    pub fn upper_body() -> Skeleton {
        Skeleton::upper_body_with(&UpperBodyGeometry::procedural())
    }

    /// The upper-body skeleton of the module table on the joint geometry `g`.
    pub fn upper_body_with(g: &UpperBodyGeometry) -> Skeleton {
        let mut s = Skeleton::empty();
        let x = DVec3::X;
        let y = DVec3::Y;
        let z = DVec3::Z;
        let pelvis = s.add("pelvis", None, g.pelvis, DQuat::IDENTITY, &[]);
        let spine = s.add(
            "spine",
            Some(pelvis),
            g.trunk[0],
            DQuat::IDENTITY,
            &[
                ("flex", x, -0.3, 0.5),
                ("lateral", z, -0.3, 0.3),
                ("twist", y, -0.5, 0.5),
            ],
        );
        let chest = s.add(
            "chest",
            Some(spine),
            g.trunk[1],
            DQuat::IDENTITY,
            &[
                ("flex", x, -0.2, 0.3),
                ("lateral", z, -0.2, 0.2),
                ("twist", y, -0.3, 0.3),
            ],
        );
        s.add(
            "neck",
            Some(chest),
            g.trunk[2],
            DQuat::IDENTITY,
            &[("flex", x, -0.4, 0.5), ("twist", y, -0.6, 0.6)],
        );
        for (k, (side, sx)) in [("l", 1.0), ("r", -1.0)].into_iter().enumerate() {
            // mirroring x → −x maps a rotation axis (a, b, c) to (a, −b, −c)
            let m = |a: DVec3| DVec3::new(a.x, sx * a.y, sx * a.z);
            let [clav_off, sh_off, el_off, wr_off] = g.arms[k];
            let clav = s.add(
                &format!("{side}_clavicle"),
                Some(chest),
                clav_off,
                DQuat::IDENTITY,
                &[
                    ("elevation", m(z), -0.1, 0.3),
                    ("protraction", m(-y), -0.2, 0.2),
                ],
            );
            let sh = s.add(
                &format!("{side}_shoulder"),
                Some(clav),
                sh_off,
                DQuat::from_axis_angle(m(z), g.shoulder_rest),
                &[
                    ("abduction", m(z), -0.9, 1.4),
                    ("flexion", m(-y), -0.8, 1.5),
                    ("twist", m(g.twist_axis), -1.0, 1.0),
                ],
            );
            let el = s.add(
                &format!("{side}_elbow"),
                Some(sh),
                el_off,
                DQuat::IDENTITY,
                &[("flex", m(g.elbow_axis), g.elbow_range.0, g.elbow_range.1)],
            );
            s.add(
                &format!("{side}_wrist"),
                Some(el),
                wr_off,
                DQuat::IDENTITY,
                &[],
            );
        }
        s
    }

    /// A skeleton without joints, to be built with [`Skeleton::add`].
    pub fn empty() -> Skeleton {
        Skeleton {
            joints: Vec::new(),
            dofs: Vec::new(),
        }
    }

    /// Appends joint `name` (its parent must exist already) with translation `offset` from the
    /// parent, fixed rotation `rest`, and degrees of freedom `(name, axis, min, max)`; returns
    /// its index.
    pub fn add(
        &mut self,
        name: &str,
        parent: Option<usize>,
        offset: DVec3,
        rest: DQuat,
        dofs: &[(&str, DVec3, f64, f64)],
    ) -> usize {
        let ids = dofs
            .iter()
            .map(|(n, a, lo, hi)| {
                self.dofs.push(Dof {
                    name: format!("{name}.{n}"),
                    axis: *a,
                    min: *lo,
                    max: *hi,
                });
                self.dofs.len() - 1
            })
            .collect();
        self.joints.push(Joint {
            name: name.to_string(),
            parent,
            offset,
            rest,
            dofs: ids,
        });
        self.joints.len() - 1
    }

    /// Index of the joint with this name.
    pub fn joint(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Checks a pose: right length, finite.
    pub fn check(&self, pose: &Pose) -> Result<()> {
        if pose.0.len() != self.dofs.len() {
            return Err(BodyError::Pose(format!(
                "{} angles for {} degrees of freedom",
                pose.0.len(),
                self.dofs.len()
            )));
        }
        if let Some(k) = pose.0.iter().position(|v| !v.is_finite()) {
            return Err(BodyError::Pose(format!(
                "angle {k} ({}) is not finite",
                self.dofs[k].name
            )));
        }
        Ok(())
    }

    /// Checks that every angle of `pose` lies in its degree of freedom's range (the poses a
    /// network was trained on); an error names the first one outside.
    pub fn check_limits(&self, pose: &Pose) -> Result<()> {
        self.check(pose)?;
        for (k, (v, d)) in pose.0.iter().zip(&self.dofs).enumerate() {
            if *v < d.min || *v > d.max {
                return Err(BodyError::Pose(format!(
                    "angle {k} ({}) = {v} rad is outside its range [{}, {}]",
                    d.name, d.min, d.max
                )));
            }
        }
        Ok(())
    }

    /// Clamps every angle into its range.
    pub fn clamp(&self, pose: &Pose) -> Pose {
        Pose(
            pose.0
                .iter()
                .zip(&self.dofs)
                .map(|(v, d)| v.clamp(d.min, d.max))
                .collect(),
        )
    }

    /// World transforms of all joints in pose θ.
    pub fn transforms(&self, pose: &Pose) -> Result<Vec<DAffine3>> {
        self.check(pose)?;
        let mut t: Vec<DAffine3> = Vec::with_capacity(self.joints.len());
        for j in &self.joints {
            let mut r = j.rest;
            for &d in &j.dofs {
                r *= DQuat::from_axis_angle(self.dofs[d].axis, pose.0[d]);
            }
            let local = DAffine3::from_rotation_translation(r, j.offset);
            t.push(match j.parent {
                Some(p) => t[p] * local,
                None => local,
            });
        }
        Ok(t)
    }
}
