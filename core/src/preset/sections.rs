//! A preset's `[dispersion]` tables belong to dispersion runs, not to one run's inputs: this
//! splits the text in two, each part keeping the lines of the other blank so that error
//! messages still give the line numbers of the file.

/// Whether a table header line (`[a.b]` or `[[a.b]]`) opens a `dispersion` table.
fn is_dispersion_header(line: &str) -> bool {
    let name = line.trim().trim_start_matches('[').trim_start();
    let name = name
        .strip_prefix("\"dispersion\"")
        .or_else(|| name.strip_prefix("dispersion"));
    name.is_some_and(|rest| {
        let rest = rest.trim_start();
        rest.starts_with('.') || rest.starts_with(']')
    })
}

/// (the text without its `[dispersion…]` tables, the text of those tables only).
pub fn split_dispersion(text: &str) -> (String, String) {
    let mut inputs = String::with_capacity(text.len());
    let mut dispersion = String::new();
    let mut inside = false;
    for line in text.lines() {
        if line.trim_start().starts_with('[') {
            inside = is_dispersion_header(line);
        }
        let (keep, blank) = if inside {
            (&mut dispersion, &mut inputs)
        } else {
            (&mut inputs, &mut dispersion)
        };
        keep.push_str(line);
        keep.push('\n');
        blank.push('\n');
    }
    (inputs, dispersion)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_dispersion_tables_go_apart_and_lines_keep_their_numbers() {
        let text = "name = \"a\"\n[rocket]\nmass_kg = 1\n[dispersion]\nsamples = 5\n\
                    [dispersion.inputs]\n\"rocket.mass_kg\" = { dist = \"normal\", sigma = 1 }\n\
                    [run]\nduration_s = 3\n";
        let (inputs, dispersion) = split_dispersion(text);
        assert_eq!(inputs.lines().count(), text.lines().count());
        assert_eq!(dispersion.lines().count(), text.lines().count());
        assert!(inputs.contains("[run]") && !inputs.contains("samples"));
        assert!(dispersion.contains("samples = 5") && !dispersion.contains("mass_kg = 1"));
        assert_eq!(inputs.lines().nth(8), Some("duration_s = 3"));
    }

    #[test]
    fn only_dispersion_headers_count() {
        assert!(is_dispersion_header("[dispersion]"));
        assert!(is_dispersion_header("[ dispersion . inputs ]"));
        assert!(!is_dispersion_header("[dispersions]"));
        assert!(!is_dispersion_header("[rocket]"));
    }
}
