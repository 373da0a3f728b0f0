//! `tessera demo` writes its pictures into the current folder and says so.

use crate::harness::TestEnv;

#[test]
fn demo_writes_pictures_in_the_current_folder() {
    let env = TestEnv::new();
    let r = env.run(&["demo"]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stdout.contains("wrote ./demo-hull.svg"), "{r:?}");
    assert!(
        r.stdout.contains("ukraine.json: 874 points (867 distinct)"),
        "{r:?}"
    );
    let svg = env.read("demo-hull.svg");
    assert!(svg.starts_with("<svg") && svg.contains("class=\"hull\""));
    let v: serde_json::Value = serde_json::from_str(&env.read("demo-hull.json")).unwrap();
    assert_eq!(v["points"], 874);
    assert_eq!(v["duplicates"].as_array().unwrap().len(), 7);
    assert_eq!(env.listing(), ["demo-hull.json", "demo-hull.svg"]);
    std::fs::create_dir(env.path("pics")).unwrap();
    assert_eq!(env.run(&["demo", "--dir", "pics"]).code, 0);
    assert!(env.path("pics/demo-hull.svg").exists());
    env.run(&["demo", "--dir", "missing"])
        .fails(2, "the folder \"missing\" does not exist");
}
