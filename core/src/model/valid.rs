//! Inputs that passed every rule; the solver relies on it and never checks again.

use super::Inputs;
use std::ops::Deref;

/// A borrowed [`Inputs`] that `preset::validate` has checked. Only that function makes one,
/// so whoever holds a `Valid` knows every value is inside its range.
#[derive(Debug, Clone, Copy)]
pub struct Valid<'a>(&'a Inputs);

impl<'a> Valid<'a> {
    pub(crate) fn new_unchecked(inputs: &'a Inputs) -> Self {
        Valid(inputs)
    }

    pub fn inputs(self) -> &'a Inputs {
        self.0
    }
}

impl Deref for Valid<'_> {
    type Target = Inputs;

    fn deref(&self) -> &Inputs {
        self.0
    }
}
