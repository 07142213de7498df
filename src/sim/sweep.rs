//! Sweeps of one or two inputs (issue 4): not built yet.
