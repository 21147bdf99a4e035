//! URDF mesh collision geometry: resolving the mesh URI (`package://`, `file://`, a path
//! relative to the URDF), reading the file (STL, COLLADA, OBJ through mesh-loader) and
//! reducing it to its convex hull (parry), once, at load.
//!
//! Hull or convex decomposition: the hull contains the mesh, so a hull that is free of
//! contact proves the mesh is, at one narrow-phase test per link; it is used whenever it
//! is at most [`HULL_VOLUME_RATIO`] times the mesh's own volume. A strongly concave mesh
//! (YuMi's body, whose hull swallows the arms' stowed pose) would then refuse poses the
//! robot takes every day, so it is decomposed instead (parry's V-HACD), each part being
//! the exact hull of the mesh triangles in it, so the parts still contain the mesh.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::{Point3, Vector3};

use super::RobotError;

/// Where `package://NAME/...` URIs are looked up: each directory is searched for a folder
/// `NAME` (directly or one level down, as ROS workspaces keep packages), in order.
#[derive(Debug, Clone, Default)]
pub struct PackagePaths {
    /// Directories, searched in order.
    pub dirs: Vec<PathBuf>,
}

impl PackagePaths {
    /// The given directories, then those of `ROS_PACKAGE_PATH` (colon-separated).
    pub fn new(dirs: Vec<PathBuf>) -> PackagePaths {
        let mut out = PackagePaths { dirs };
        if let Some(env) = std::env::var_os("ROS_PACKAGE_PATH") {
            out.dirs
                .extend(std::env::split_paths(&env).filter(|p| !p.as_os_str().is_empty()));
        }
        out
    }

    /// Only the given directories (no environment): for tests and library users who want
    /// full control.
    pub fn only(dirs: Vec<PathBuf>) -> PackagePaths {
        PackagePaths { dirs }
    }
}

/// A mesh reduced to the vertices of its convex hull, in the link's collision frame with
/// the URDF `scale` applied, m.
#[derive(Debug, Clone)]
pub struct ConvexMesh {
    /// The URI as the URDF gives it.
    pub uri: String,
    /// The file it resolved to.
    pub path: PathBuf,
    /// Number of vertices of the mesh file (all meshes of the file together).
    pub mesh_vertices: usize,
    /// Vertices of the convex hull.
    pub hull: Arc<Vec<Point3<f64>>>,
    /// For a concave mesh: the vertices of each convex part of its decomposition (the
    /// collision shape is their union); empty when the hull is the shape.
    pub parts: Arc<Vec<Vec<Point3<f64>>>>,
    /// Volume enclosed by the mesh (0 if it is not closed) and by its hull, m^3.
    pub volumes: (f64, f64),
    /// The collision shape built from the above, once (the collision model of every task
    /// of this robot shares it).
    pub shape: Arc<std::sync::OnceLock<parry3d_f64::shape::SharedShape>>,
    /// How far the farthest mesh vertex lies outside the polyhedron of `hull` (quickhull
    /// merges nearly coplanar faces, leaving a few micrometres out), m: the collision
    /// shape is the hull grown by this margin (a rounded hull), so it contains the mesh.
    pub margin: f64,
}

/// Resolves a mesh URI of the URDF at `urdf_dir`. `package://NAME/REST` is looked up in
/// `packages`, then in the URDF's ancestors (a folder NAME in an ancestor, or an ancestor
/// that is itself called NAME); `file://` is an absolute path; anything else is a path
/// relative to the URDF. Returns the path, or the places searched.
pub fn resolve_uri(
    uri: &str,
    urdf_dir: Option<&Path>,
    packages: &PackagePaths,
) -> Result<PathBuf, Vec<PathBuf>> {
    if let Some(rest) = uri.strip_prefix("package://") {
        let (name, tail) = rest.split_once('/').unwrap_or((rest, ""));
        let mut tried = Vec::new();
        let mut candidates = Vec::new();
        for dir in &packages.dirs {
            candidates.push(dir.join(name).join(tail));
            if dir.file_name().is_some_and(|f| f == name) {
                candidates.push(dir.join(tail));
            }
            // One level down: a workspace `src/` holding package folders.
            if let Ok(entries) = std::fs::read_dir(dir) {
                let mut subs: Vec<PathBuf> = entries
                    .filter_map(|e| e.ok())
                    .map(|e| e.path())
                    .filter(|p| p.is_dir())
                    .collect();
                subs.sort();
                for sub in subs {
                    candidates.push(sub.join(name).join(tail));
                }
            }
        }
        if let Some(start) = urdf_dir {
            for anc in start.ancestors() {
                if anc.file_name().is_some_and(|f| f == name) {
                    candidates.push(anc.join(tail));
                }
                candidates.push(anc.join(name).join(tail));
            }
        }
        for c in candidates {
            if c.is_file() {
                return Ok(c);
            }
            tried.push(c);
        }
        Err(tried)
    } else if let Some(abs) = uri.strip_prefix("file://") {
        let p = PathBuf::from(abs);
        if p.is_file() {
            Ok(p)
        } else {
            Err(vec![p])
        }
    } else {
        let p = match urdf_dir {
            Some(d) => d.join(uri),
            None => PathBuf::from(uri),
        };
        if p.is_file() {
            Ok(p)
        } else {
            Err(vec![p])
        }
    }
}

/// Reads the mesh file at `path` (format from its extension: .stl, .dae, .obj, any
/// case), scales it, and returns its hull. `link` and `uri` name it in errors.
pub fn load_convex_mesh(
    path: &Path,
    uri: &str,
    scale: Vector3<f64>,
    link: &str,
    origin: &str,
) -> Result<ConvexMesh, RobotError> {
    let bad = |what: String| RobotError::BadMesh {
        origin: origin.to_string(),
        link: link.to_string(),
        uri: uri.to_string(),
        what,
    };
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    if !matches!(ext.as_str(), "stl" | "dae" | "obj") {
        return Err(bad(format!(
            "file {} has extension '{ext}'; expected .stl, .dae or .obj",
            path.display()
        )));
    }
    if !scale.iter().all(|s| s.is_finite() && *s != 0.0) {
        return Err(bad(format!(
            "scale [{}, {}, {}] must be finite and non-zero",
            scale.x, scale.y, scale.z
        )));
    }
    let scene = mesh_loader::Loader::default()
        .merge_meshes(true)
        .load(path)
        .map_err(|e| bad(format!("cannot read {}: {e}", path.display())))?;
    let mut points = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::new();
    for mesh in &scene.meshes {
        let offset = points.len() as u32;
        faces.extend(mesh.faces.iter().map(|f| f.map(|i| i + offset)));
        for v in &mesh.vertices {
            let p = Point3::new(
                f64::from(v[0]) * scale.x,
                f64::from(v[1]) * scale.y,
                f64::from(v[2]) * scale.z,
            );
            if !p.coords.iter().all(|c| c.is_finite()) {
                return Err(bad(format!("{} has a non-finite vertex", path.display())));
            }
            points.push(p);
        }
    }
    let mesh_vertices = points.len();
    if mesh_vertices < 4 {
        return Err(bad(format!(
            "{} has {mesh_vertices} vertices; a collision mesh needs a volume (at least 4)",
            path.display()
        )));
    }
    // The hull of one vertex per HULL_GRID cell: far fewer hull vertices (each collision
    // query walks them), and the margin below grows it back over every vertex.
    let hull = hull_vertices(&grid_points(&points, HULL_GRID)).ok_or_else(|| {
        bad(format!(
            "{}: its {mesh_vertices} vertices span no volume (flat or degenerate mesh)",
            path.display()
        ))
    })?;
    let mesh_volume = enclosed_volume(&points, &faces).abs();
    let hull_volume = hull_volume(&hull);
    let parts = if mesh_volume > 0.0 && hull_volume > HULL_VOLUME_RATIO * mesh_volume {
        decompose(&points, &faces)
    } else {
        Vec::new()
    };
    let unique = unique_points(&points);
    let margin = if parts.is_empty() {
        outside_distance(&hull, &unique)
    } else {
        // Each vertex against its nearest part.
        use parry3d_f64::query::PointQuery;
        let v = |p: &Point3<f64>| parry3d_f64::math::Vector::new(p.x, p.y, p.z);
        let polys: Vec<_> = parts
            .iter()
            .filter_map(|part| {
                let glam: Vec<_> = part.iter().map(v).collect();
                parry3d_f64::shape::ConvexPolyhedron::from_convex_hull(&glam)
            })
            .collect();
        let pose = parry3d_f64::math::Pose::identity();
        unique
            .iter()
            .map(|p| {
                polys
                    .iter()
                    .map(|poly| {
                        if outside_distance_poly(poly, std::slice::from_ref(p)) == 0.0 {
                            0.0
                        } else {
                            poly.distance_to_point(&pose, v(p), true)
                        }
                    })
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    };
    // GJK's distances are accurate to about a nanometre: grow by that much more, so
    // that the shape holds every vertex however it is queried.
    let margin = if margin > 0.0 {
        margin * (1.0 + 1e-6) + MARGIN_SLACK
    } else {
        0.0
    };
    Ok(ConvexMesh {
        uri: uri.to_string(),
        path: path.to_path_buf(),
        mesh_vertices,
        hull: Arc::new(hull),
        parts: Arc::new(parts),
        volumes: (mesh_volume, hull_volume),
        margin,
        shape: Arc::new(std::sync::OnceLock::new()),
    })
}

/// Added to a non-zero containment margin for the accuracy of the distance queries, m.
pub const MARGIN_SLACK: f64 = 1e-8;

/// A hull more than this many times the mesh's volume is too coarse: the mesh is
/// decomposed into convex parts instead.
pub const HULL_VOLUME_RATIO: f64 = 1.5;

/// Volume enclosed by a closed triangle mesh (signed: positive for outward faces), m^3.
pub fn enclosed_volume(points: &[Point3<f64>], faces: &[[u32; 3]]) -> f64 {
    faces
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(|i| points[i as usize].coords);
            a.dot(&b.cross(&c)) / 6.0
        })
        .sum()
}

/// Volume of the convex hull of `points`, m^3.
fn hull_volume(points: &[Point3<f64>]) -> f64 {
    let glam: Vec<_> = points
        .iter()
        .map(|p| parry3d_f64::math::Vector::new(p.x, p.y, p.z))
        .collect();
    let (v, f) = parry3d_f64::transformation::convex_hull(&glam);
    let v: Vec<Point3<f64>> = v.iter().map(|p| Point3::new(p.x, p.y, p.z)).collect();
    enclosed_volume(&v, &f).abs()
}

/// V-HACD convex parts of a mesh, each the exact hull of the mesh triangles it holds.
fn decompose(points: &[Point3<f64>], faces: &[[u32; 3]]) -> Vec<Vec<Point3<f64>>> {
    use parry3d_f64::transformation::vhacd::{VHACDParameters, VHACD};
    let glam: Vec<_> = points
        .iter()
        .map(|p| parry3d_f64::math::Vector::new(p.x, p.y, p.z))
        .collect();
    let decomposition = VHACD::decompose(&VHACDParameters::default(), &glam, faces, true);
    decomposition
        .compute_exact_convex_hulls(&glam, faces)
        .into_iter()
        .filter(|(v, _)| v.len() >= 4)
        .map(|(v, _)| v.iter().map(|p| Point3::new(p.x, p.y, p.z)).collect())
        .collect()
}

/// The largest distance of any of `points` outside the convex polyhedron of `hull`
/// (0 if all lie inside). Points inside every face plane are inside; only the others get
/// an exact distance query.
pub fn outside_distance(hull: &[Point3<f64>], points: &[Point3<f64>]) -> f64 {
    let v = |p: &Point3<f64>| parry3d_f64::math::Vector::new(p.x, p.y, p.z);
    let glam: Vec<_> = hull.iter().map(v).collect();
    let Some(poly) = parry3d_f64::shape::ConvexPolyhedron::from_convex_hull(&glam) else {
        return 0.0;
    };
    outside_distance_poly(&poly, points)
}

fn outside_distance_poly(
    poly: &parry3d_f64::shape::ConvexPolyhedron,
    points: &[Point3<f64>],
) -> f64 {
    use parry3d_f64::query::PointQuery;
    // Merged nearly coplanar facets: the face's innermost vertex sets its plane, so that
    // no point outside the polyhedron passes the filter unqueried.
    let planes: Vec<(Vector3<f64>, f64)> = poly
        .faces()
        .iter()
        .map(|f| {
            let n = Vector3::new(f.normal.x, f.normal.y, f.normal.z);
            let first = f.first_vertex_or_edge as usize;
            let ids = &poly.vertices_adj_to_face()[first..first + f.num_vertices_or_edges as usize];
            let d = ids
                .iter()
                .map(|&i| {
                    let a = poly.points()[i as usize];
                    n.dot(&Vector3::new(a.x, a.y, a.z))
                })
                .fold(f64::INFINITY, f64::min);
            (n, d)
        })
        .collect();
    let pose = parry3d_f64::math::Pose::identity();
    points
        .iter()
        .filter(|p| planes.iter().any(|(n, d)| n.dot(&p.coords) - d > -1e-9))
        .map(|p| poly.distance_to_point(&pose, parry3d_f64::math::Vector::new(p.x, p.y, p.z), true))
        .fold(0.0, f64::max)
}

/// Edge of the grid cells whose first vertex alone enters the hull, m: the hull then lies
/// within about this much of the exact one, inside it, and the containment margin makes
/// up the difference.
pub const HULL_GRID: f64 = 0.005;

/// One point of `points` per cubic cell of edge `cell` (the first in order).
fn grid_points(points: &[Point3<f64>], cell: f64) -> Vec<Point3<f64>> {
    let mut seen = std::collections::HashSet::new();
    points
        .iter()
        .filter(|p| seen.insert(p.coords.map(|c| (c / cell).floor() as i64)))
        .copied()
        .collect()
}

/// `points` with exact duplicates removed (STL repeats every vertex once per triangle).
fn unique_points(points: &[Point3<f64>]) -> Vec<Point3<f64>> {
    let mut seen = std::collections::HashSet::new();
    points
        .iter()
        .filter(|p| seen.insert([p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]))
        .copied()
        .collect()
}

/// The vertices of the convex hull of `points` (parry's quickhull), `None` if they span
/// no volume.
pub fn hull_vertices(points: &[Point3<f64>]) -> Option<Vec<Point3<f64>>> {
    let glam: Vec<parry3d_f64::math::Vector> = points
        .iter()
        .map(|p| parry3d_f64::math::Vector::new(p.x, p.y, p.z))
        .collect();
    let poly = parry3d_f64::shape::ConvexPolyhedron::from_convex_hull(&glam)?;
    let verts: Vec<Point3<f64>> = poly
        .points()
        .iter()
        .map(|v| Point3::new(v.x, v.y, v.z))
        .collect();
    if verts.len() < 4 {
        return None;
    }
    Some(verts)
}
