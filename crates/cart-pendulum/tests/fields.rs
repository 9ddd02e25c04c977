//! The field table is the one source of every field's name, default, range and slider: a
//! bad row must fail here, not reach the CLI or the page.

use cart_pendulum::{field, limits, Config, ConfigError, Field, FieldKind, FIELDS};
use std::collections::HashSet;

/// Everything wrong with `rows`, one line each (empty when the table is sound).
fn table_problems(rows: &[Field]) -> Vec<String> {
    let mut problems = Vec::new();
    let mut names = HashSet::new();
    for f in rows {
        let name = f.name;
        if name.is_empty() || f.symbol.is_empty() || f.label.is_empty() || f.meaning.is_empty() {
            problems.push(format!("{name:?}: empty name, symbol, label or meaning"));
        }
        if !names.insert(name) {
            problems.push(format!("{name}: appears twice"));
        }
        match &f.kind {
            FieldKind::Number(n) => {
                if n.range.field != name || n.range.unit != f.unit {
                    problems.push(format!("{name}: range names another field or unit"));
                }
                if !n.range.contains(n.default) {
                    problems.push(format!("{name}: default {} outside {}", n.default, n.range));
                }
                if !(n.display.scale.is_finite() && n.display.scale > 0.0) {
                    problems.push(format!("{name}: display scale must be positive"));
                }
                if let Some(s) = n.slider {
                    let (lo, hi) = (s.min / n.display.scale, s.max / n.display.scale);
                    let inside = n.range.contains(lo) && n.range.contains(hi);
                    if !inside || s.min >= s.max || s.step <= 0.0 || s.step > s.max - s.min {
                        problems.push(format!("{name}: slider {s:?} not inside {}", n.range));
                    }
                }
            }
            FieldKind::Choice(c) => {
                if !c.choices.iter().any(|choice| choice.name == c.default) {
                    problems.push(format!("{name}: default {:?} is not a choice", c.default));
                }
                let mut config = Config::default();
                for choice in c.choices {
                    if (c.set)(&mut config, choice.name).is_err() || (c.get)(&config) != choice.name
                    {
                        problems.push(format!(
                            "{name}: choice {} does not round-trip",
                            choice.name
                        ));
                    }
                }
            }
        }
    }
    problems
}

#[test]
fn the_field_table_has_no_problems() {
    assert_eq!(table_problems(FIELDS), Vec::<String>::new());
}

#[test]
fn a_row_with_an_empty_name_a_default_outside_its_range_or_a_wide_slider_is_caught() {
    let m1 = *field("m1").unwrap();
    let mut empty = m1;
    empty.name = "";
    let mut bad_default = m1;
    let mut wide_slider = m1;
    if let (FieldKind::Number(d), FieldKind::Number(s)) =
        (&mut bad_default.kind, &mut wide_slider.kind)
    {
        d.default = -1.0;
        s.slider.as_mut().unwrap().max = 5000.0;
    }
    for (what, row) in [
        ("empty name", empty),
        ("bad default", bad_default),
        ("wide slider", wide_slider),
    ] {
        assert!(!table_problems(&[row]).is_empty(), "{what} passed");
    }
    let twice = table_problems(&[m1, m1]);
    assert!(twice.iter().any(|p| p.contains("twice")), "{twice:?}");
}

#[test]
fn the_default_config_holds_every_rows_default_and_is_valid() {
    let config = Config::default();
    config.validate().unwrap();
    for f in FIELDS {
        match &f.kind {
            FieldKind::Number(n) => assert_eq!((n.get)(&config), n.default, "{}", f.name),
            FieldKind::Choice(c) => assert_eq!((c.get)(&config), c.default, "{}", f.name),
        }
    }
    // The report's experiment 2 under RK4 (docs/physics.md's defaults).
    assert_eq!(config.params.m2, 0.3);
    assert_eq!(config.forcing.frequency, 0.5);
    assert_eq!(config.params.k_spring, 0.0);
}

#[test]
fn each_numeric_rows_accessors_read_and_write_its_own_slot_and_no_other() {
    for (i, f) in FIELDS.iter().enumerate() {
        let Some(n) = f.number() else { continue };
        let mut config = Config::default();
        // A value inside the range that differs from every default.
        let value = if n.range.contains(n.range.max * 0.37) {
            n.range.max * 0.37
        } else {
            n.range.min
        };
        (n.set)(&mut config, value);
        assert_eq!((n.get)(&config), value, "{}", f.name);
        for (j, other) in FIELDS.iter().enumerate() {
            if let (true, Some(o)) = (i != j, other.number()) {
                assert_eq!(
                    (o.get)(&config),
                    o.default,
                    "{} changed {}",
                    f.name,
                    other.name
                );
            }
        }
    }
}

#[test]
fn the_named_limits_are_the_tables_ranges() {
    for (named, name) in [
        (limits::M1, "m1"),
        (limits::K_SPRING, "k_spring"),
        (limits::THETA0, "theta0"),
        (limits::DURATION, "duration"),
    ] {
        assert_eq!(named, field(name).unwrap().number().unwrap().range);
    }
    assert_eq!(limits::K_SPRING.to_string(), "0 ≤ k_spring ≤ 10000 N/m");
}

#[test]
fn validation_reports_the_first_bad_field_in_table_order() {
    let mut config = Config::default();
    config.params.k_spring = -1.0;
    config.dt = 0.0;
    match config.validate() {
        Err(ConfigError::OutOfRange { range, value }) => {
            assert_eq!((range.field, value), ("k_spring", -1.0));
        }
        other => panic!("{other:?}"),
    }
}
