use super::*;

fn file(text: &str) -> SweepFile {
    toml::from_str(text).unwrap()
}

#[test]
fn axes_expand_as_product_or_zip_with_exact_ends() {
    let a = Axis {
        key: AxisKeys::One("k".into()),
        values: None,
        range: None,
        geomspace: Some(Span {
            start: 0.1,
            stop: 1000.0,
            num: 5,
        }),
    };
    let v: Vec<String> = a.values().unwrap().into_iter().flatten().collect();
    assert_eq!(v, ["0.1", "1.0", "10.0", "100.0", "1000.0"]);
    let f = file(
        r#"
        [sweep]
        name = "s"
        scene = "../../scenes/rigid_wall.toml"
        [set]
        "time.max_steps" = 2
        [[axis]]
        key = "bubble.z0"
        range = { start = 1.5, stop = 2.5, num = 3 }
        [[axis]]
        key = "bubble.panels"
        values = [16, 20]
        "#,
    );
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
    let p = plan(&here, &f, &crate::system::check).unwrap();
    assert_eq!(p.cases.len(), 6);
    assert_eq!(p.cases[1].axes[0].1, "1.5");
    assert_eq!(p.cases[1].axes[1].1, "20");
    let ids: std::collections::BTreeSet<_> = p.cases.iter().map(|c| &c.id).collect();
    assert_eq!(ids.len(), 6);
    let mut z = f.clone();
    z.sweep.combine = Combine::Zip;
    assert!(plan(&here, &z, &crate::system::check)
        .unwrap_err()
        .contains("zip"));
}

#[test]
fn a_variant_axis_sets_several_keys_together_inside_a_product() {
    let f = file(
        r#"
        [sweep]
        name = "s"
        scene = "../../scenes/compliant_sphere.toml"
        [[axis]]
        key = ["coupling.scheme", "coupling.acceleration"]
        values = [["serial_implicit", "aitken"], ["parallel_implicit", "iqn_ils"]]
        [[axis]]
        key = "structure.fe.mass_ratio"
        values = [226.0, 56.0, 10.0]
        "#,
    );
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
    let p = plan(&here, &f, &crate::system::check).unwrap();
    assert_eq!(p.cases.len(), 6);
    assert_eq!(p.axis_keys().count(), 3);
    assert_eq!(p.axis_groups[0].len(), 2);
    let c = &p.cases[4];
    assert_eq!(
        c.axes[0],
        ("coupling.scheme".into(), "\"parallel_implicit\"".into())
    );
    assert_eq!(
        c.axes[1],
        ("coupling.acceleration".into(), "\"iqn_ils\"".into())
    );
    assert_eq!(c.axes[2], ("structure.fe.mass_ratio".into(), "56.0".into()));
    // a value that is not one entry per key is refused
    let mut bad = f.clone();
    bad.axes[0].values = Some(vec![toml::Value::String("serial_implicit".into())]);
    let e = plan(&here, &bad, &crate::system::check).unwrap_err();
    assert!(e.contains("one per key"), "{e}");
}

#[test]
fn one_bad_case_refuses_the_sweep_naming_case_and_key() {
    let f = file(
        r#"
        [sweep]
        name = "s"
        scene = "../../scenes/rigid_wall.toml"
        [[axis]]
        key = "bubble.r0"
        values = [0.4, 5.0]
        "#,
    );
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
    let e = plan(&here, &f, &crate::system::check).unwrap_err();
    assert!(e.contains("case 2") && e.contains("bubble.r0"), "{e}");
}

#[test]
fn the_id_is_the_effective_scene() {
    // the same scene written twice (a fixed key equal to its default) has one id
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
    let f = |extra: &str| {
        file(&format!(
            "[sweep]\nname = \"s\"\nscene = \"../../scenes/rigid_wall.toml\"\n{extra}[[axis]]\nkey = \"bubble.z0\"\nvalues = [1.5]\n"
        ))
    };
    let a = plan(&here, &f(""), &crate::system::check).unwrap();
    let b = plan(
        &here,
        &f("[set]\n\"bubble.panels\" = 30\n"),
        &crate::system::check,
    )
    .unwrap();
    assert_eq!(a.cases[0].id, b.cases[0].id);
}

fn plan_of(text: &str) -> Result<Plan, String> {
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
    plan(&here, &file(text), &crate::system::check)
}

const HEAD: &str = "[sweep]\nname = \"s\"\nscene = \"../../scenes/rigid_wall.toml\"\n";

/// Sizes a sweep file sets are bounded before anything is expanded: an axis of a billion (or
/// i64::MAX) values, a product past [`MAX_CASES`], a timeout no timer can hold.
#[test]
fn sweep_sizes_are_bounded_before_anything_is_expanded() {
    for num in ["1000000000", "9223372036854775807"] {
        let e = plan_of(&format!(
            "{HEAD}[[axis]]\nkey = \"bubble.z0\"\nrange = {{ start = 1.5, stop = 2.5, num = {num} }}\n"
        ))
        .unwrap_err();
        assert!(
            e.contains(&format!("{num} values")) && e.contains("10000"),
            "{e}"
        );
    }
    let e = plan_of(&format!(
        "{HEAD}[[axis]]\nkey = \"bubble.z0\"\nrange = {{ start = 1.5, stop = 2.5, num = 1000 }}\n\
         [[axis]]\nkey = \"bubble.r0\"\nrange = {{ start = 0.1, stop = 0.2, num = 1000 }}\n"
    ))
    .unwrap_err();
    assert!(
        e.contains("1000000 cases") && e.contains("at most 10000"),
        "{e}"
    );
    for t in ["1e300", "1e7", "0", "-1", "nan"] {
        let e = plan_of(&format!("{HEAD}timeout_s = {t}\n")).unwrap_err();
        assert!(
            e.contains("sweep.timeout_s") && e.contains("30 days"),
            "{t}: {e}"
        );
    }
    assert!(plan_of(&format!("{HEAD}timeout_s = 2592000\n")).is_ok());
}

/// A key on two axes, a key given twice in `[set]`, and `collect` names that are not summary
/// fields (or would break the CSV header) are refused, naming them.
#[test]
fn a_sweep_table_cannot_misstate_what_ran() {
    let e = plan_of(&format!(
        "{HEAD}[[axis]]\nkey = \"bubble.z0\"\nvalues = [1.5]\n[[axis]]\nkey = [\"bubble.r0\", \"bubble.z0\"]\nvalues = [[0.1, 3.0]]\n"
    ))
    .unwrap_err();
    assert!(e.contains("axis 1 and axis 2: both set bubble.z0"), "{e}");
    let e = plan_of(&format!(
        "{HEAD}[set]\n\"bubble.z0\" = 1.5\n[set.bubble]\nz0 = 2.0\n"
    ))
    .unwrap_err();
    assert!(e.contains("set: bubble.z0 is given twice"), "{e}");
    for bad in [
        "\"no_such_field\"",
        "\"steps,r_eq_max\"",
        "\"steps\\nx\"",
        "\"steps\", \"steps\"",
    ] {
        let e = plan_of(&format!("{HEAD}collect = [{bad}]\n")).unwrap_err();
        assert!(e.contains("sweep.collect"), "{bad}: {e}");
    }
    let p = plan_of(&format!(
        "{HEAD}collect = [\"steps\", \"end_reason\", \"r_eq_minima\"]\n"
    ))
    .unwrap();
    assert_eq!(p.fields, ["steps", "end_reason", "r_eq_minima"]);
}
