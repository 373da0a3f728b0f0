//! Polygon-mesh output: OFF, OBJ and ascii PLY. The mesh holds only the vertices it uses; their
//! input point indices go into a comment (OFF, OBJ) and a `uint index` vertex property (PLY), so
//! the mesh can be matched back to the input.

use std::io::{self, Write};

/// Which mesh format to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshFormat {
    /// Object File Format.
    Off,
    /// Wavefront OBJ.
    Obj,
    /// Stanford PLY (ascii).
    Ply,
}

/// A mesh to write: `vertices[k]` is input point `ids[k]`; faces index into `vertices`.
pub struct Mesh<'a, F> {
    /// Vertex positions.
    pub vertices: &'a [[f64; 3]],
    /// The input index of each vertex.
    pub ids: &'a [u32],
    /// Faces, counter-clockwise seen from outside.
    pub faces: &'a [F],
    /// One line saying what the mesh is.
    pub comment: &'a str,
}

/// Writes `mesh` in `format`. Coordinates are written in the shortest form that reads back to
/// the same f64.
///
/// # Errors
/// I/O errors of `w`.
pub fn write<F: AsRef<[u32]>>(
    w: &mut dyn Write,
    format: MeshFormat,
    mesh: &Mesh<'_, F>,
) -> io::Result<()> {
    let ids = mesh
        .ids
        .iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(" ");
    match format {
        MeshFormat::Off => {
            writeln!(w, "OFF")?;
            writeln!(w, "# {}", mesh.comment)?;
            writeln!(w, "# input indices of the vertices: {ids}")?;
            writeln!(w, "{} {} 0", mesh.vertices.len(), mesh.faces.len())?;
            for [x, y, z] in mesh.vertices {
                writeln!(w, "{x:?} {y:?} {z:?}")?;
            }
            for f in mesh.faces {
                let f = f.as_ref();
                write!(w, "{}", f.len())?;
                for i in f {
                    write!(w, " {i}")?;
                }
                writeln!(w)?;
            }
        }
        MeshFormat::Obj => {
            writeln!(w, "# {}", mesh.comment)?;
            writeln!(w, "# input indices of the vertices: {ids}")?;
            for [x, y, z] in mesh.vertices {
                writeln!(w, "v {x:?} {y:?} {z:?}")?;
            }
            for f in mesh.faces {
                write!(w, "f")?;
                for i in f.as_ref() {
                    write!(w, " {}", u64::from(*i) + 1)?;
                }
                writeln!(w)?;
            }
        }
        MeshFormat::Ply => {
            let max_corners = mesh
                .faces
                .iter()
                .map(|f| f.as_ref().len())
                .max()
                .unwrap_or(0);
            let count_type = if max_corners <= 255 { "uchar" } else { "uint" };
            writeln!(w, "ply")?;
            writeln!(w, "format ascii 1.0")?;
            writeln!(w, "comment {}", mesh.comment)?;
            writeln!(w, "element vertex {}", mesh.vertices.len())?;
            writeln!(w, "property double x")?;
            writeln!(w, "property double y")?;
            writeln!(w, "property double z")?;
            writeln!(w, "property uint index")?;
            writeln!(w, "element face {}", mesh.faces.len())?;
            writeln!(w, "property list {count_type} uint vertex_indices")?;
            writeln!(w, "end_header")?;
            for ([x, y, z], id) in mesh.vertices.iter().zip(mesh.ids) {
                writeln!(w, "{x:?} {y:?} {z:?} {id}")?;
            }
            for f in mesh.faces {
                let f = f.as_ref();
                write!(w, "{}", f.len())?;
                for i in f {
                    write!(w, " {i}")?;
                }
                writeln!(w)?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::{obj_off, ply, Coords};

    #[test]
    fn every_format_reads_back() {
        let vertices = [
            [0.0, 0.0, 0.0],
            [1e300, 0.0, 0.0],
            [0.0, 1e-300, 0.0],
            [0.0, 0.0, 0.1],
        ];
        let faces = [[0u32, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]];
        let mesh = Mesh {
            vertices: &vertices,
            ids: &[4, 5, 6, 7],
            faces: &faces,
            comment: "test tetrahedron",
        };
        let want_faces: Vec<Vec<u32>> = faces.iter().map(|f| f.to_vec()).collect();
        for format in [MeshFormat::Off, MeshFormat::Obj, MeshFormat::Ply] {
            let mut out = Vec::new();
            write(&mut out, format, &mesh).unwrap();
            let set = match format {
                MeshFormat::Off => obj_off::read_off(&out[..], "m"),
                MeshFormat::Obj => obj_off::read_obj(&out[..], "m"),
                MeshFormat::Ply => ply::read(&out[..], "m"),
            }
            .unwrap();
            assert_eq!(set.coords, Coords::D3(vertices.to_vec()), "{format:?}");
            assert_eq!(set.faces, want_faces, "{format:?}");
        }
    }
}
