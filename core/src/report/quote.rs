//! User text inside a message: control characters escaped, so that a message stays one line,
//! and cut to a length a person reads.

/// Characters of quoted input a message keeps.
pub const MAX_QUOTED: usize = 80;

/// `text` with control characters escaped (`\n`, `\0`, `\u{1b}`) and, past
/// [`MAX_QUOTED`] characters, cut with `…`.
pub fn quote(text: &str) -> String {
    let mut out = String::new();
    for (i, c) in text.chars().enumerate() {
        if i == MAX_QUOTED {
            out.push('…');
            break;
        }
        push_escaped(&mut out, c);
    }
    out
}

/// `text` whole with its control characters escaped: one line whatever it holds.
pub fn one_line(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    text.chars().for_each(|c| push_escaped(&mut out, c));
    out
}

fn push_escaped(out: &mut String, c: char) {
    match c {
        '\n' => out.push_str("\\n"),
        '\r' => out.push_str("\\r"),
        '\t' => out.push_str("\\t"),
        '\0' => out.push_str("\\0"),
        c if c.is_control() => out.extend(c.escape_unicode()),
        c => out.push(c),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped_and_long_text_cut() {
        assert_eq!(quote("a\nb\0c\u{1b}[2J"), "a\\nb\\0c\\u{1b}[2J");
        let long = quote(&"x".repeat(10_000));
        assert_eq!(long.chars().count(), MAX_QUOTED + 1);
        assert!(long.ends_with('…'));
        assert_eq!(one_line("α\nβ"), "α\\nβ");
    }
}
