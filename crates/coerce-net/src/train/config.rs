//! What defines a run: the loss, μ and its learning, the optimiser, the network shape.

use crate::model::NetConfig;
use crate::{NetError, Result};
use coerce_physics::quasistatic::{LinearSolver, Preconditioner};
use serde::{Deserialize, Serialize};

/// Which loss the network trains with.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Mode {
    /// Vertex loss on r̂ ([31]).
    Baseline,
    /// Vertex loss on the inextensibility projection (Sec. 4).
    Inextensible,
    /// Vertex loss on the quasistatic equilibrium (Sec. 6).
    Quasistatic,
}

impl std::str::FromStr for Mode {
    type Err = NetError;
    fn from_str(s: &str) -> Result<Self> {
        Ok(match s {
            "baseline" => Mode::Baseline,
            "inextensible" => Mode::Inextensible,
            "quasistatic" => Mode::Quasistatic,
            m => {
                return Err(NetError::Input(format!(
                    "unknown mode {m:?} (baseline, inextensible, quasistatic)"
                )))
            }
        })
    }
}

/// How μ is treated in quasistatic mode.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum MuLearning {
    /// Fixed at the initial value.
    Fixed,
    /// One learned μ (Sec. 6.1).
    Global,
    /// One learned μ_i per vertex (Sec. 6.2).
    PerVertex,
}

/// Everything that defines a run.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TrainConfig {
    /// Loss.
    pub mode: Mode,
    /// μ (quasistatic): fixed value or initial value of the learned one.
    pub mu: f64,
    /// Whether and how μ is learned.
    pub learn_mu: MuLearning,
    /// Strain limit of the inextensibility layer.
    pub eps: f64,
    /// Epochs.
    pub epochs: usize,
    /// Mini-batch size.
    pub batch_size: usize,
    /// Adam learning rate of the network.
    pub lr: f64,
    /// Adam learning rate of log μ.
    pub mu_lr: f64,
    /// Weight of the image loss (0: off).
    pub image_loss_weight: f64,
    /// Weight of the face-normal loss on the output (0: off).
    #[serde(default)]
    pub normal_loss_weight: f64,
    /// Seed (initialization and batch order).
    pub seed: u64,
    /// Use only the first this many training samples (all if None).
    pub max_train: Option<usize>,
    /// Network shape (its `dofs` and `panels` are filled from the data set).
    pub net: NetConfig,
    /// Train the network in double precision (for gradient checks; the device's default
    /// float type is switched for the whole process).
    #[serde(default)]
    pub f64: bool,
    /// Quasistatic prior: start each example's solve from its equilibrium of the previous
    /// epoch (falling back to r̂ when that fails). Off: every solve starts from r̂.
    #[serde(default = "yes")]
    pub warm_start: bool,
    /// Linear solver of the quasistatic prior's Newton iterations.
    #[serde(default)]
    pub quasistatic_solver: LinearSolver,
    /// Preconditioner of the quasistatic prior's Newton steps by PCG
    /// ([`coerce_physics::QuasistaticParams::newton_preconditioner`]).
    #[serde(default = "block_jacobi")]
    pub quasistatic_preconditioner: Preconditioner,
}

fn yes() -> bool {
    true
}

fn block_jacobi() -> Preconditioner {
    Preconditioner::BlockJacobi
}

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            mode: Mode::Baseline,
            mu: 1.0,
            learn_mu: MuLearning::Fixed,
            eps: 0.1,
            epochs: 50,
            batch_size: 16,
            lr: 1e-3,
            mu_lr: 0.05,
            image_loss_weight: 0.0,
            normal_loss_weight: 0.0,
            seed: 0,
            max_train: None,
            net: NetConfig {
                dofs: 0,
                hidden: 256,
                base_channels: 256,
                resolution: 64,
                panels: 0,
            },
            f64: false,
            warm_start: true,
            quasistatic_solver: LinearSolver::Auto,
            quasistatic_preconditioner: Preconditioner::BlockJacobi,
        }
    }
}

impl TrainConfig {
    /// Checks the fields a run cannot start with.
    pub fn validate(&self) -> Result<()> {
        let r = self.net.resolution;
        if r < 8 || !r.is_power_of_two() {
            return Err(NetError::Input(format!(
                "resolution {r} must be a power of two ≥ 8"
            )));
        }
        if self.batch_size == 0 {
            return Err(NetError::Input("the batch size must be at least 1".into()));
        }
        // (name, value, whether 0 is allowed): every float of a run is finite, and so is
        // everything written into config.json
        for (name, v, zero_ok) in [
            ("learning rate (--lr)", self.lr, true),
            ("μ (--mu)", self.mu, false),
            ("learning rate of log μ (--mu-lr)", self.mu_lr, true),
            ("strain limit ε (--eps)", self.eps, true),
            (
                "image-loss weight (--image-loss)",
                self.image_loss_weight,
                true,
            ),
            (
                "normal-loss weight (--normal-loss)",
                self.normal_loss_weight,
                true,
            ),
        ] {
            let ok = v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0));
            if !ok {
                let want = if zero_ok { "≥ 0" } else { "> 0" };
                return Err(NetError::Input(format!(
                    "the {name} must be a finite number {want}, got {v}"
                )));
            }
        }
        if self.mu.ln().abs() > 50.0 {
            return Err(NetError::Input(format!(
                "μ = {} is outside the range the layers can use (e^±50)",
                self.mu
            )));
        }
        Ok(())
    }
}
