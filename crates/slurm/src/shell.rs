//! Shell words: arguments quoted for bash, with the task number `{task}` written as
//! the script's variable `$k`.

/// The placeholder of the task number in a command's arguments.
pub const TASK: &str = "{task}";

/// `s` as one bash word: unquoted when it holds only characters that bash never
/// interprets, else in single quotes (a `'` inside written `'\''`).
pub fn quote(s: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "_./:=+,-@%".contains(c);
    if !s.is_empty() && s.chars().all(plain) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

/// `s` as one bash word, with every [`TASK`] replaced by `"$k"`.
pub fn word(s: &str) -> String {
    if !s.contains(TASK) {
        return quote(s);
    }
    s.split(TASK)
        .map(|piece| {
            if piece.is_empty() {
                String::new()
            } else {
                quote(piece)
            }
        })
        .collect::<Vec<_>>()
        .join("\"$k\"")
}

/// The arguments as a command line of bash words, each as given (a `{task}` in
/// them stays).
pub fn literal(args: &[String]) -> String {
    args.iter().map(|a| quote(a)).collect::<Vec<_>>().join(" ")
}

/// The arguments as a command line of bash words, [`TASK`] standing for `"$k"`.
pub fn line(args: &[String]) -> String {
    args.iter().map(|a| word(a)).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_survive_bash() {
        assert_eq!(quote("--dx"), "--dx");
        assert_eq!(quote("-3:3:9"), "-3:3:9");
        assert_eq!(quote("a b"), "'a b'");
        assert_eq!(quote("it's"), r"'it'\''s'");
        assert_eq!(quote(""), "''");
        assert_eq!(quote("$HOME"), "'$HOME'");
        assert_eq!(word("{task}/4"), "\"$k\"/4");
        assert_eq!(word("/d/part-{task}.csv"), "/d/part-\"$k\".csv");
        // What bash makes of the words: the same strings back (k = 3).
        let args = ["it's", "a b", "$x", "p-{task}.csv", "*"].map(String::from);
        let script = format!("k=3; printf '%s\\n' {}", line(&args));
        let out = std::process::Command::new("bash")
            .arg("-c")
            .arg(&script)
            .output()
            .expect("bash runs");
        let text = String::from_utf8(out.stdout).unwrap();
        assert_eq!(text, "it's\na b\n$x\np-3.csv\n*\n");
    }
}
