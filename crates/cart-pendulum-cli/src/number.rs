//! The one number grammar of the page's boxes, permalinks and this CLI (README "Numbers",
//! cases in `tests/reference/number-grammar.txt`): decimal only, so `0x10`, `1,5`, `inf`
//! and `NaN` are refused everywhere rather than read three different ways.

/// Reads `text` (surrounding spaces ignored) as an optional sign, digits with an optional
/// point, and an optional exponent; `None` for anything else. A valid text too large for a
/// double (`1e309`) reads as infinity, which the field's range then refuses as too large.
pub fn parse_number(text: &str) -> Option<f64> {
    let s = text.trim();
    let b = s.as_bytes();
    let digits = |mut i: usize| {
        let start = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        (i, i - start)
    };
    let sign = |i: usize| usize::from(i < b.len() && (b[i] == b'+' || b[i] == b'-'));
    let mut i = sign(0);
    let (end, whole) = digits(i);
    i = end;
    let mut fraction = 0;
    if i < b.len() && b[i] == b'.' {
        (i, fraction) = digits(i + 1);
    }
    if whole + fraction == 0 {
        return None;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        i += sign(i);
        let (end, exponent) = digits(i);
        if exponent == 0 {
            return None;
        }
        i = end;
    }
    if i != b.len() {
        return None;
    }
    s.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::parse_number;

    #[test]
    fn the_shared_cases_are_read_as_the_page_reads_them() {
        let cases = include_str!("../../../tests/reference/number-grammar.txt");
        let mut checked = 0;
        for line in cases.lines().filter(|l| !l.starts_with('#')) {
            let (verdict, text) = line.split_once(' ').unwrap_or((line, ""));
            let read = parse_number(text);
            match verdict {
                "accept" => assert!(read.is_some(), "{text:?} must be a number"),
                "refuse" => assert_eq!(read, None, "{text:?} must be refused"),
                _ => panic!("bad case line {line:?}"),
            }
            checked += 1;
        }
        assert!(checked > 20);
        assert_eq!(parse_number("1e-4"), Some(1e-4));
        assert_eq!(parse_number(" 2.5E+3 "), Some(2500.0));
    }
}
