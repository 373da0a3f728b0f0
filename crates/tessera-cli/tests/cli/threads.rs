//! See: issue 12, defect 3 (`triangulate --threads 1` and the default gave the same triangles
//! in another order). Every command that works in parallel writes the same bytes for every
//! thread count: 1, 2, 3, 4, 8 and the default.

use crate::harness::TestEnv;

/// `n` points with jitter on a grid, as text: enough for the parallel build's splits
/// (2¹⁷ points and more), with exact duplicates and cocircular quadruples.
fn points(n: usize) -> String {
    let side = (n as f64).sqrt().ceil() as u64;
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut out = String::with_capacity(n * 24);
    for i in 0..n as u64 {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        // Every 16th point on the lattice exactly (cocircular squares), every 97th a copy.
        let (dx, dy) = if i % 16 == 0 {
            (0.0, 0.0)
        } else {
            (
                (s % 1000) as f64 / 1000.0,
                ((s >> 20) % 1000) as f64 / 1000.0,
            )
        };
        let j = if i % 97 == 96 { i - 1 } else { i };
        let (x, y) = ((j % side) as f64 + dx, (j / side) as f64 + dy);
        out.push_str(&format!("{x} {y}\n"));
    }
    out
}

fn same_for_every_thread_count(env: &TestEnv, args: &[&str], ext: &str) {
    let mut outputs = Vec::new();
    for threads in [None, Some("1"), Some("2"), Some("3"), Some("4"), Some("8")] {
        let name = format!("out-{}.{ext}", threads.unwrap_or("default"));
        let mut a: Vec<&str> = args.to_vec();
        if let Some(t) = threads {
            a.extend(["--threads", t]);
        }
        a.extend(["-q", "-o", &name]);
        let r = env.run(&a);
        assert_eq!(r.code, 0, "{args:?} {threads:?}: {r:?}");
        outputs.push((threads, env.read(&name)));
    }
    for (threads, out) in &outputs[1..] {
        assert!(
            out == &outputs[0].1,
            "{args:?}: --threads {threads:?} differs from the default"
        );
    }
}

#[test]
fn parallel_commands_write_the_same_bytes_for_every_thread_count() {
    let env = TestEnv::new();
    let input = env.write("p.txt", points(300_000));
    let p = input.to_str().expect("utf-8 path");
    same_for_every_thread_count(&env, &["triangulate", p], "json");
    same_for_every_thread_count(&env, &["emst", p], "json");
    same_for_every_thread_count(&env, &["voronoi", p], "json");
    same_for_every_thread_count(&env, &["voronoi", p, "--clip", "10,10,400,300"], "geojson");
    same_for_every_thread_count(&env, &["voronoi", p, "--clip", "10,10,400,300"], "json");
    // Queries half a unit right of points: lattice points' queries tie between two sites.
    let shifted: String = points(50_000)
        .lines()
        .map(|l| {
            let (x, y) = l.split_once(' ').expect("x y");
            format!("{} {y}\n", x.parse::<f64>().expect("x") + 0.5)
        })
        .collect();
    let q = env.write("q.txt", shifted);
    let q = q.to_str().expect("utf-8 path");
    same_for_every_thread_count(&env, &["nearest", p, q], "json");
    same_for_every_thread_count(&env, &["nearest", p, q, "-k", "7"], "geojson");
    same_for_every_thread_count(&env, &["nearest", p, q, "--radius", "1.5"], "json");
}
