//! How long work reports what it does: an observer the caller implements (the binary draws
//! progress bars and prints lines; tests stay silent).

/// The observer of a pipeline, a benchmark or an evaluation.
pub trait Progress: Sync {
    /// A line for the user: a stage starting, a step done, a result.
    fn note(&self, line: &str);
    /// Work within a step: `done` of `total` units, `what` naming the step.
    fn advance(&self, what: &str, done: usize, total: usize);
    /// The step reported by [`Progress::advance`] is over.
    fn finish(&self) {}
}

/// Reports nothing.
pub struct Silent;

impl Progress for Silent {
    fn note(&self, _: &str) {}
    fn advance(&self, _: &str, _: usize, _: usize) {}
}
