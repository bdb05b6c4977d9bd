//! Domain checks shared by the settings' `validate()` methods: each names the field it
//! rejects.

use crate::{PhysicsError, Result};

/// `v` finite and > 0.
pub fn positive(name: &str, v: f64) -> Result<()> {
    if v > 0.0 && v.is_finite() {
        return Ok(());
    }
    Err(PhysicsError::Param(format!(
        "{name} = {v} must be finite and > 0"
    )))
}

/// `v` finite and ≥ 0.
pub fn nonnegative(name: &str, v: f64) -> Result<()> {
    if v >= 0.0 && v.is_finite() {
        return Ok(());
    }
    Err(PhysicsError::Param(format!(
        "{name} = {v} must be finite and ≥ 0"
    )))
}

/// `v` in (0, 1).
pub fn unit_open(name: &str, v: f64) -> Result<()> {
    if v > 0.0 && v < 1.0 {
        return Ok(());
    }
    Err(PhysicsError::Param(format!(
        "{name} = {v} must be in (0, 1)"
    )))
}

/// `v` in (0, 1].
pub fn unit_half_open(name: &str, v: f64) -> Result<()> {
    if v > 0.0 && v <= 1.0 {
        return Ok(());
    }
    Err(PhysicsError::Param(format!(
        "{name} = {v} must be in (0, 1]"
    )))
}

/// `v` ≥ 1.
pub fn at_least_one(name: &str, v: usize) -> Result<()> {
    if v >= 1 {
        return Ok(());
    }
    Err(PhysicsError::Param(format!("{name} must be at least 1")))
}
