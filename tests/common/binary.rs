//! The `tumble` binary, run from the outside as a user would.

use std::ffi::OsStr;
use std::io::Write;
use std::process::{Command, Output, Stdio};

/// One invocation of the binary: arguments, then optional environment and standard input.
/// Without `stdin` the program reads an empty, closed input.
pub struct Tumble {
    command: Command,
    stdin: Option<Vec<u8>>,
}

impl Tumble {
    pub fn new(args: &[&str]) -> Self {
        let mut command = Command::new(env!("CARGO_BIN_EXE_tumble"));
        command.args(args);
        Self {
            command,
            stdin: None,
        }
    }

    /// One more argument that need not be UTF-8, such as a path.
    pub fn arg(mut self, arg: impl AsRef<OsStr>) -> Self {
        self.command.arg(arg);
        self
    }

    pub fn env(mut self, key: &str, value: &str) -> Self {
        self.command.env(key, value);
        self
    }

    pub fn stdin(mut self, input: impl Into<Vec<u8>>) -> Self {
        self.stdin = Some(input.into());
        self
    }

    /// Runs it to the end and returns its exit status, stdout and stderr.
    pub fn output(mut self) -> Output {
        let Some(input) = self.stdin else {
            return self.command.output().expect("the binary runs");
        };
        let mut child = self
            .command
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the binary runs");
        let mut pipe = child.stdin.take().expect("a piped stdin");
        // A writer of its own, so that a program which writes before it reads cannot block us.
        let writer = std::thread::spawn(move || {
            // The program may exit without reading it all; that is its right.
            let _ = pipe.write_all(&input);
        });
        let out = child.wait_with_output().expect("the binary runs");
        writer.join().expect("stdin writer");
        out
    }
}

/// Runs the binary with `args` and nothing else.
pub fn tumble(args: &[&str]) -> Output {
    Tumble::new(args).output()
}

pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Asserts that the command succeeded; `what` names it in the failure message.
pub fn assert_success(out: &Output, what: &str) {
    assert!(out.status.success(), "{what}: {}", stderr(out));
}

/// The JSON that a command which must succeed prints.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = tumble(args);
    assert_success(&out, &format!("{args:?}"));
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

/// Asserts that the command exited with `code` and said why in exactly one line on stderr,
/// which it returns; `what` names the command in the failure message.
pub fn one_line_error(out: &Output, code: i32, what: &str) -> String {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(code), "{what}: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{what}: one line, got {err}"
    );
    err
}
