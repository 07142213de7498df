//! End to end: the real binary in a pseudo-terminal (a tmux pane), driven by keys and read
//! back from the screen. Without tmux on PATH the tests are reported as ignored, and under
//! `CI=true` they fail instead: CI must run them. libtest-mimic (harness = false) is what lets a
//! test decide at run time that it is ignored.

use libtest_mimic::{Arguments, Completion, Trial};
use std::process::{Command, ExitCode};
use std::time::{Duration, Instant};

mod common;

/// Only a hung program gets near this; the test asserts on screens, never on time.
const HANG: Duration = Duration::from_secs(60);

struct Tmux {
    socket: String,
}

impl Tmux {
    /// `label` keeps the servers of tests that run at once apart.
    fn start(label: &str, command: &str, width: u16, height: u16) -> Option<Self> {
        let tmux = Self {
            socket: format!("tumble-pty-{label}-{}", std::process::id()),
        };
        let status = tmux
            .cmd(&["new-session", "-d", "-s", "t", "-x", &width.to_string()])
            .args(["-y", &height.to_string(), command])
            .status()
            .ok()?;
        status.success().then_some(tmux)
    }

    /// A private server (`-L`), so the test never touches anyone's sessions.
    fn cmd(&self, args: &[&str]) -> Command {
        let mut c = Command::new("tmux");
        c.args(["-L", &self.socket, "-f", "/dev/null"]).args(args);
        c
    }

    fn keys(&self, keys: &[&str]) {
        for k in keys {
            let ok = self.cmd(&["send-keys", "-t", "t", k]).status().unwrap();
            assert!(ok.success(), "send-keys {k}");
        }
    }

    fn screen(&self) -> String {
        let out = self
            .cmd(&["capture-pane", "-p", "-t", "t"])
            .output()
            .unwrap();
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    fn wait_for(&self, text: &str) -> String {
        self.wait_until(|screen| screen.contains(text), &format!("showed {text:?}"))
    }

    fn wait_for_gone(&self, text: &str) -> String {
        self.wait_until(
            |screen| !screen.contains(text),
            &format!("cleared {text:?}"),
        )
    }

    fn wait_until(&self, done: impl Fn(&str) -> bool, what: &str) -> String {
        let start = Instant::now();
        loop {
            let screen = self.screen();
            if done(&screen) {
                return screen;
            }
            assert!(
                start.elapsed() < HANG,
                "never {what}; the screen was:\n{screen}"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        let _ = self.cmd(&["kill-server"]).status();
    }
}

fn tmux_works() -> bool {
    Command::new("tmux")
        .arg("-V")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// A pty test, run where tmux works; otherwise ignored, or failed under `CI=true`.
fn pty_trial(name: &'static str, test: fn()) -> Trial {
    Trial::ignorable_test(name, move || {
        if tmux_works() {
            test();
            return Ok(Completion::Completed);
        }
        common::unavailable(
            "tmux not found on PATH",
            "the explorer's pty tests must run, so install tmux (.ci/run does)",
        )
    })
}

fn main() -> ExitCode {
    let trials = vec![
        pty_trial(
            "the_explorer_solves_overlays_edits_sweeps_and_quits_cleanly",
            the_explorer_solves_overlays_edits_sweeps_and_quits_cleanly,
        ),
        pty_trial(
            "a_tiny_window_says_so_instead_of_crashing",
            a_tiny_window_says_so_instead_of_crashing,
        ),
        pty_trial(
            "a_c_locale_or_a_plain_term_gets_plain_ascii",
            a_c_locale_or_a_plain_term_gets_plain_ascii,
        ),
    ];
    libtest_mimic::run(&Arguments::from_args(), trials).exit_code()
}

fn the_explorer_solves_overlays_edits_sweeps_and_quits_cleanly() {
    let dir = std::env::temp_dir().join(format!("tumble-pty-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let command = format!(
        "cd {} && LC_ALL= LANG=C.UTF-8 {} tui ariane5-om; echo tumble-exit=$?; sleep 30",
        dir.display(),
        env!("CARGO_BIN_EXE_tumble")
    );
    let tmux = Tmux::start("explore", &command, 100, 30).expect("tmux starts a session");

    let screen = tmux.wait_for("solved in");
    assert!(screen.contains("fall mode"), "{screen}");
    assert!(screen.contains("OM"), "{screen}");

    tmux.keys(&["b"]);
    tmux.wait_for("minus *");

    tmux.keys(&["?"]);
    tmux.wait_for("Help");
    // Esc and a key that follows it in the same read would arrive as Alt+key.
    tmux.keys(&["Escape"]);
    tmux.wait_for_gone("Help ·");

    // α₀ = 85° tumbles: the first field of the second pane.
    tmux.keys(&["Tab", "Enter", "C-u", "85", "Enter"]);
    tmux.wait_for("initial.alpha_deg = 85");
    tmux.wait_for("FRM");

    tmux.keys(&["Enter", "C-u", "oops", "Enter"]);
    tmux.wait_for("not a number");

    // w offers α₀ over 80…90°, swept in the background on Enter; the row of 81° becomes
    // the value.
    tmux.keys(&["w"]);
    tmux.wait_for("80:90:1");
    tmux.keys(&["Enter"]);
    tmux.wait_for("Sweep of initial.alpha_deg · 80 … 90 deg");
    tmux.keys(&["Up", "Up", "Up", "Up", "Enter"]);
    tmux.wait_for("initial.alpha_deg = 81 from the sweep");
    tmux.keys(&["Escape"]);
    let screen = tmux.wait_for("sweep closed");
    let alpha = screen.lines().find(|l| l.contains("attack"));
    assert!(alpha.is_some_and(|l| l.contains(" 81 deg")), "{screen}");

    // d disperses these inputs in the background; an edit clears it, Esc closes it.
    tmux.keys(&["d"]);
    tmux.wait_for("Dispersion of ariane5-om");
    // The first block of samples fills the histogram in.
    let screen = tmux.wait_for("bars by mode");
    assert!(
        screen.contains("q0.95") && screen.contains("Wilson"),
        "{screen}"
    );
    assert!(screen.contains("│█"), "a histogram bar: {screen}");
    tmux.keys(&["+"]);
    tmux.wait_for("the inputs changed");
    tmux.keys(&["u", "Escape"]);
    tmux.wait_for("dispersion closed");

    // o pins this run; it stays, dimmed, while another preset is opened.
    tmux.keys(&["o"]);
    tmux.wait_for("pinned (o)");
    tmux.keys(&["p", "Enter"]);
    tmux.wait_for("opened ariane5-frm");
    let screen = tmux.wait_for("pinned (o)");
    assert!(screen.contains("pin ariane5-om"), "{screen}");

    // At 100× the whole run plays in two seconds, through the impact to its end.
    tmux.keys(&["]", "]", "]", "]", "Space"]);
    tmux.wait_for("×100");
    tmux.wait_for("after impact");
    tmux.wait_for("paused t = 200.0 s");
    tmux.keys(&["o"]);
    tmux.wait_for("pin cleared");

    tmux.keys(&["q"]);
    let screen = tmux.wait_for("tumble-exit=");
    assert!(screen.contains("tumble-exit=0"), "{screen}");
    // Back on the normal screen: the explorer's panes are gone.
    assert!(!screen.contains("fall mode"), "{screen}");
    std::fs::remove_dir_all(&dir).unwrap();
}

fn a_tiny_window_says_so_instead_of_crashing() {
    let command = format!(
        "{}; echo tumble-exit=$?; sleep 30",
        env!("CARGO_BIN_EXE_tumble")
    );
    let tmux = Tmux::start("tiny", &command, 40, 10).expect("tmux starts a session");
    tmux.wait_for("too small");
    tmux.keys(&["q"]);
    assert!(tmux.wait_for("tumble-exit=").contains("tumble-exit=0"));
}

/// Every character on the screen is printable ASCII.
fn assert_plain(screen: &str) {
    let stray: Vec<char> = screen
        .chars()
        .filter(|&c| c != '\n' && !(' '..='~').contains(&c))
        .collect();
    assert!(stray.is_empty(), "not ASCII: {stray:?}\n{screen}");
}

fn a_c_locale_or_a_plain_term_gets_plain_ascii() {
    let bin = env!("CARGO_BIN_EXE_tumble");
    for (label, env, args) in [
        ("locale", "LC_ALL= LC_CTYPE= LANG=C", ""),
        ("term", "LC_ALL= LANG=C.UTF-8 TERM=vt100", ""),
        ("flag", "LC_ALL= LANG=C.UTF-8", "--ascii"),
        ("tuiflag", "LC_ALL= LANG=C.UTF-8", "tui --ascii"),
    ] {
        let command = format!("{env} {bin} {args}; echo tumble-exit=$?; sleep 30");
        let tmux = Tmux::start(label, &command, 100, 30).expect("tmux starts a session");
        let screen = tmux.wait_for("solved in");
        assert_plain(&screen);
        tmux.keys(&["?"]);
        assert_plain(&tmux.wait_for("Help"));
        tmux.keys(&["Escape"]);
        tmux.wait_for_gone("Esc closes");
        tmux.keys(&["Space"]);
        assert_plain(&tmux.wait_for("playing"));
        tmux.keys(&["d"]);
        assert_plain(&tmux.wait_for("bars by mode"));
        tmux.keys(&["Escape"]);
        tmux.wait_for("dispersion c");
        tmux.keys(&["q"]);
        assert!(
            tmux.wait_for("tumble-exit=").contains("tumble-exit=0"),
            "{label}"
        );
    }
}
