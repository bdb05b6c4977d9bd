//! The training plan of `coerce demo` and `coerce reproduce`: which runs (the baseline and the
//! prior runs of Tables 1 and 3), each with its typed key, label, folder and configuration.

use crate::{ExperimentError, Result};
use coerce_net::train::{Mode, MuLearning, TrainConfig};

/// Which families of prior runs a pipeline trains, evaluates and reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Families {
    /// The inextensibility prior (Table 1, Table 2).
    pub inextensible: bool,
    /// The quasistatic prior (Table 3).
    pub quasistatic: bool,
}

impl Families {
    /// Both families.
    pub const ALL: Families = Families {
        inextensible: true,
        quasistatic: true,
    };

    /// From names (`inextensible`, `quasistatic`); none: every family.
    pub fn from_names(names: &[String]) -> Result<Families> {
        if names.is_empty() {
            return Ok(Families::ALL);
        }
        let mut f = Families {
            inextensible: false,
            quasistatic: false,
        };
        for o in names {
            match o.as_str() {
                "inextensible" => f.inextensible = true,
                "quasistatic" => f.quasistatic = true,
                _ => {
                    return Err(ExperimentError::Input(format!(
                        "unknown family {o:?} in --only (inextensible, quasistatic)"
                    )))
                }
            }
        }
        Ok(f)
    }
}

/// One run of the plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RunKey {
    /// The network without a prior.
    Baseline,
    /// Fine-tuned with the inextensibility prior (Sec. 4.1).
    Inextensible,
    /// Fine-tuned with the quasistatic prior at a fixed μ (Sec. 6).
    Quasistatic {
        /// The μ.
        mu: f64,
    },
    /// Fine-tuned with the quasistatic prior, one μ learned (Sec. 6.1).
    LearnedMu {
        /// Its initial value.
        from: f64,
    },
    /// Fine-tuned with the quasistatic prior, one μ_i learned per vertex from 0.1 (Sec. 6.2).
    LearnedMuPerVertex,
}

impl RunKey {
    /// The run's folder name under `OUT/runs/`.
    pub fn folder(self) -> String {
        match self {
            RunKey::Baseline => "baseline".into(),
            RunKey::Inextensible => "inextensible".into(),
            RunKey::Quasistatic { mu } => format!("quasistatic-mu{mu}"),
            RunKey::LearnedMu { from } => format!("quasistatic-learn-mu-from{from}"),
            RunKey::LearnedMuPerVertex => "quasistatic-learn-mu-per-vertex".into(),
        }
    }

    /// The run's name in the report and in progress lines.
    pub fn label(self) -> String {
        match self {
            RunKey::Baseline => "baseline".into(),
            RunKey::Inextensible => "inextensible".into(),
            RunKey::Quasistatic { mu } => format!("quasistatic μ = {mu}"),
            RunKey::LearnedMu { from } => format!("learned μ from {from}"),
            RunKey::LearnedMuPerVertex => "learned μ_i".into(),
        }
    }

    /// The loss it trains with.
    pub fn mode(self) -> Mode {
        match self {
            RunKey::Baseline => Mode::Baseline,
            RunKey::Inextensible => Mode::Inextensible,
            _ => Mode::Quasistatic,
        }
    }

    /// Its (initial) μ.
    pub fn mu(self) -> f64 {
        match self {
            RunKey::Baseline | RunKey::Inextensible => 1.0,
            RunKey::Quasistatic { mu } => mu,
            RunKey::LearnedMu { from } => from,
            RunKey::LearnedMuPerVertex => 0.1,
        }
    }

    /// Whether and how μ is learned.
    pub fn learning(self) -> MuLearning {
        match self {
            RunKey::LearnedMu { .. } => MuLearning::Global,
            RunKey::LearnedMuPerVertex => MuLearning::PerVertex,
            _ => MuLearning::Fixed,
        }
    }

    /// Whether it learns μ (globally or per vertex).
    pub fn learns_mu(self) -> bool {
        self.learning() != MuLearning::Fixed
    }
}

/// How long every run trains.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// Epochs of the baseline network.
    pub epochs: usize,
    /// Epochs of each prior run (fine-tuned from the baseline).
    pub prior_epochs: usize,
    /// Minibatch size of every run.
    pub batch_size: usize,
}

impl Schedule {
    /// The baseline's configuration.
    pub fn baseline(&self) -> TrainConfig {
        TrainConfig {
            epochs: self.epochs,
            batch_size: self.batch_size,
            ..TrainConfig::default()
        }
    }

    /// The configuration of a run (prior runs fine-tune at a learning rate of 3e-4).
    pub fn config(&self, key: RunKey) -> TrainConfig {
        if key == RunKey::Baseline {
            return self.baseline();
        }
        TrainConfig {
            mode: key.mode(),
            mu: key.mu(),
            learn_mu: key.learning(),
            epochs: self.prior_epochs,
            lr: 3e-4,
            ..self.baseline()
        }
    }
}

/// The prior runs to train after the baseline, and the μ of the baseline's quasistatic
/// postprocess rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// The prior runs, in training order.
    pub runs: Vec<RunKey>,
    /// The μ of Table 3's postprocess-only rows (empty without the quasistatic family).
    pub postprocess_mus: Vec<f64>,
}

impl Plan {
    /// The demo's plan (`full = false`: one fixed-μ run at `mu`, one learned μ from 1) or
    /// every variant of Tables 1 and 3 (`full`: μ = 1, 0.1, 0.01 fixed and learned from
    /// each, and per-vertex μ_i), of `families` only.
    pub fn new(full: bool, mu: f64, families: Families) -> Plan {
        let mus: Vec<f64> = if full { vec![1.0, 0.1, 0.01] } else { vec![mu] };
        let starts: Vec<f64> = if full {
            vec![1.0, 0.1, 0.01]
        } else {
            vec![1.0]
        };
        let mut runs = vec![RunKey::Inextensible];
        runs.extend(mus.iter().map(|&mu| RunKey::Quasistatic { mu }));
        runs.extend(starts.iter().map(|&from| RunKey::LearnedMu { from }));
        if full {
            runs.push(RunKey::LearnedMuPerVertex);
        }
        runs.retain(|k| match k.mode() {
            Mode::Inextensible => families.inextensible,
            _ => families.quasistatic,
        });
        Plan {
            runs,
            postprocess_mus: if families.quasistatic {
                mus
            } else {
                Vec::new()
            },
        }
    }
}
