//! The `tumble` program's two front ends over `tumble-core`: the headless commands ([`cli`])
//! and the terminal explorer ([`tui`]). The binary's `main` picks one; neither imports the
//! other. They are a library so that tests and benchmarks can drive them.

pub mod cli;
pub mod tui;
