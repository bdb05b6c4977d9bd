//! How a solve ended: one status type for both layers and the simulator's implicit solves,
//! carried by every solution's stats and by every [`crate::PhysicsError::NotConverged`].

use serde::{Deserialize, Serialize};

/// The outcome of a solver run. The first four are successes (a solution is returned), the
/// others are failures (an error is returned, with the status in it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SolverStatus {
    /// The input already satisfied every constraint: `r* = r̂`, the Jacobian is the identity
    /// (inextensibility layer).
    AlreadyFeasible,
    /// Converged to the tolerance (the quasistatic Newton iterations).
    #[default]
    Solved,
    /// The interior point identified the active set and the active-set polish took the
    /// solution to machine precision, certified by the KKT conditions of Eq. 2
    /// (inextensibility layer; the usual case).
    Polished,
    /// The polish could not certify the KKT conditions (a degenerate active set); the
    /// interior point's solution is returned once its relative gap meets
    /// [`crate::inextensible::IpmParams::answer_gap`] (at the latest at its tightest
    /// tolerance), and the backward pass
    /// differentiates its reduced Newton matrix (inextensibility layer).
    InteriorPointOnly,
    /// The iteration budget was used up and the last iterate returned, as the settings asked
    /// ([`crate::quasistatic::OnIterationLimit::ReturnLast`]: the simulator's fixed Newton
    /// budget per time step).
    BudgetReached,
    /// The iteration limit was reached without meeting the tolerance.
    IterationLimit,
    /// No step along the search direction decreased the merit function.
    LineSearchFailed,
    /// The Newton matrix gave no descent direction.
    NoDescentDirection,
    /// The interior point's step length fell to zero (a cone boundary blocks every step).
    StepTooShort,
    /// A residual, an iterate or the solution is not finite.
    NumericalError,
}

impl SolverStatus {
    /// Whether a solution is returned with this status.
    pub fn is_success(self) -> bool {
        matches!(
            self,
            Self::AlreadyFeasible
                | Self::Solved
                | Self::Polished
                | Self::InteriorPointOnly
                | Self::BudgetReached
        )
    }

    /// Whether the returned solution meets the solver's tolerance (a success other than
    /// [`SolverStatus::BudgetReached`]).
    pub fn is_converged(self) -> bool {
        self.is_success() && self != Self::BudgetReached
    }

    /// A short description, as in error messages.
    pub fn describe(self) -> &'static str {
        match self {
            Self::AlreadyFeasible => "input already feasible",
            Self::Solved => "solved",
            Self::Polished => "polished",
            Self::InteriorPointOnly => "interior point only",
            Self::BudgetReached => "iteration budget reached",
            Self::IterationLimit => "iteration limit",
            Self::LineSearchFailed => "line search failed",
            Self::NoDescentDirection => "no descent direction",
            Self::StepTooShort => "step length fell to zero",
            Self::NumericalError => "non-finite values",
        }
    }
}

impl std::fmt::Display for SolverStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.describe())
    }
}
