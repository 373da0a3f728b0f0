//! `TestEnv`: a fresh temporary directory, files written into it, and the binary run there.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};

static NEXT: AtomicU32 = AtomicU32::new(0);

/// A temporary working directory, removed on drop.
pub struct TestEnv {
    pub dir: PathBuf,
}

/// What a run of the binary gave.
#[derive(Debug)]
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

impl Run {
    /// Asserts success and returns the stdout parsed as JSON.
    pub fn json(&self) -> serde_json::Value {
        assert_eq!(self.code, 0, "failed: {self:?}");
        serde_json::from_str(&self.stdout).unwrap_or_else(|e| panic!("not json ({e}): {self:?}"))
    }

    /// Asserts failure with `code` and one error line containing `needle`.
    pub fn fails(&self, code: i32, needle: &str) {
        assert_eq!(self.code, code, "exit code: {self:?}");
        assert!(self.stdout.is_empty(), "nothing on stdout: {self:?}");
        let lines: Vec<&str> = self
            .stderr
            .lines()
            .filter(|l| l.starts_with("error:"))
            .collect();
        assert_eq!(lines.len(), 1, "one error line: {self:?}");
        assert!(
            lines[0].contains(needle),
            "{:?} should contain {needle:?}",
            lines[0]
        );
    }
}

impl TestEnv {
    pub fn new() -> TestEnv {
        let dir = std::env::temp_dir().join(format!(
            "tessera-cli-test-{}-{}",
            std::process::id(),
            NEXT.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a temporary directory can be created");
        TestEnv { dir }
    }

    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    pub fn write(&self, name: &str, contents: impl AsRef<[u8]>) -> PathBuf {
        let p = self.path(name);
        std::fs::write(&p, contents).expect("test files can be written");
        p
    }

    pub fn read(&self, name: &str) -> String {
        std::fs::read_to_string(self.path(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
    }

    /// The names in the directory, sorted.
    pub fn listing(&self) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(&self.dir)
            .expect("the directory exists")
            .map(|e| {
                e.expect("readable entry")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect();
        v.sort();
        v
    }

    pub fn run(&self, args: &[&str]) -> Run {
        self.run_stdin(args, None)
    }

    pub fn run_stdin(&self, args: &[&str], stdin: Option<&[u8]>) -> Run {
        let mut child = Command::new(env!("CARGO_BIN_EXE_tessera"))
            .args(args)
            .current_dir(&self.dir)
            .stdin(if stdin.is_some() {
                Stdio::piped()
            } else {
                Stdio::null()
            })
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the binary runs");
        if let Some(input) = stdin {
            let mut pipe = child.stdin.take().expect("stdin is piped");
            pipe.write_all(input).expect("stdin accepts the input");
        }
        let out = child.wait_with_output().expect("the binary finishes");
        Run {
            code: out.status.code().unwrap_or(-1),
            stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        }
    }
}

impl Drop for TestEnv {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// A file of ../shared/data, or `None` (with a printed note) when it is missing — except
/// under CI (`CI` set), where a missing file fails the test instead of letting it pass
/// without running.
pub fn shared_data(rel: &str) -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data")
        .join(rel);
    if p.exists() {
        Some(p)
    } else if std::env::var_os("CI").is_some() {
        panic!(
            "{} is missing: CI must provide ../shared/data (see .ci/run)",
            p.display()
        );
    } else {
        println!(
            "note: {} is missing; skipping this check (under CI this fails)",
            p.display()
        );
        None
    }
}

/// The vertices array of a hull json.
pub fn vertices(v: &serde_json::Value) -> Vec<u64> {
    v["vertices"]
        .as_array()
        .unwrap_or_else(|| panic!("no vertices in {v}"))
        .iter()
        .map(|x| x.as_u64().expect("indices are integers"))
        .collect()
}

/// A binary PLY: float x y z, a double `quality`, a uchar/int face list.
pub fn binary_ply(points: &[[f32; 3]], faces: &[[i32; 3]], big: bool) -> Vec<u8> {
    let mut out = format!(
        "ply\nformat binary_{}_endian 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty double quality\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        if big { "big" } else { "little" },
        points.len(),
        faces.len()
    )
    .into_bytes();
    for p in points {
        for c in p {
            out.extend(if big {
                c.to_be_bytes()
            } else {
                c.to_le_bytes()
            });
        }
        out.extend(if big {
            1f64.to_be_bytes()
        } else {
            1f64.to_le_bytes()
        });
    }
    for f in faces {
        out.push(3);
        for i in f {
            out.extend(if big {
                i.to_be_bytes()
            } else {
                i.to_le_bytes()
            });
        }
    }
    out
}
