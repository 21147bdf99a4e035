//! The collision geometry as triangle meshes, for drawing (the 3D plan viewer): every
//! robot body in its link's frame and every environment object in the root frame, the
//! shapes the checks use (hulls, not the visual meshes).

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::shape::Shape;

use super::model::CollisionModel;

/// Segments round a ball, capsule or cylinder.
const ROUND_SUBDIVISIONS: u32 = 24;

/// A triangle mesh.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions.
    pub vertices: Vec<Point3<f64>>,
    /// Triangles as vertex indices, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleMesh {
    fn append(&mut self, pose: &Isometry3<f64>, vertices: &[Point3<f64>], triangles: &[[u32; 3]]) {
        let base = self.vertices.len() as u32;
        self.vertices.extend(vertices.iter().map(|v| pose * v));
        self.triangles.extend(
            triangles
                .iter()
                .map(|t| [t[0] + base, t[1] + base, t[2] + base]),
        );
    }
}

fn points(v: Vec<parry3d_f64::math::Vector>) -> Vec<Point3<f64>> {
    v.into_iter().map(|p| Point3::new(p.x, p.y, p.z)).collect()
}

/// Vertices grown by `r` along their mean face normal (a round hull's border, drawn as
/// its inner hull pushed out; exact on flat faces, within r (1 - cos) at the edges).
fn grown(vertices: &[Point3<f64>], triangles: &[[u32; 3]], r: f64) -> Vec<Point3<f64>> {
    let mut normals = vec![Vector3::zeros(); vertices.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| vertices[i as usize]);
        let n = (b - a).cross(&(c - a));
        if let Some(n) = n.try_normalize(1e-15) {
            for &i in t {
                normals[i as usize] += n;
            }
        }
    }
    vertices
        .iter()
        .zip(&normals)
        .map(|(v, n)| v + n.try_normalize(1e-15).unwrap_or_else(Vector3::zeros) * r)
        .collect()
}

/// Appends `shape` at `pose` to `out`. Shapes the model never builds are drawn as their
/// bounding box.
fn add_shape(shape: &dyn Shape, pose: &Isometry3<f64>, out: &mut TriangleMesh) {
    let (v, t) = if let Some(s) = shape.as_cuboid() {
        let (v, t) = s.to_trimesh();
        (points(v), t)
    } else if let Some(s) = shape.as_ball() {
        let (v, t) = s.to_trimesh(ROUND_SUBDIVISIONS, ROUND_SUBDIVISIONS / 2);
        (points(v), t)
    } else if let Some(s) = shape.as_capsule() {
        let (v, t) = s.to_trimesh(ROUND_SUBDIVISIONS, ROUND_SUBDIVISIONS / 2);
        (points(v), t)
    } else if let Some(s) = shape.as_cylinder() {
        let (v, t) = s.to_trimesh(ROUND_SUBDIVISIONS);
        (points(v), t)
    } else if let Some(s) = shape.as_convex_polyhedron() {
        let (v, t) = s.to_trimesh();
        (points(v), t)
    } else if let Some(s) = shape.as_round_convex_polyhedron() {
        let (v, t) = s.inner_shape.to_trimesh();
        let v = points(v);
        (grown(&v, &t, s.border_radius), t)
    } else if let Some(c) = shape.as_compound() {
        for (part_pose, part) in c.shapes() {
            let iso: Isometry3<f64> = (*part_pose).into();
            add_shape(part.as_ref(), &(pose * iso), out);
        }
        return;
    } else {
        let b = shape.compute_local_aabb();
        let half = (b.maxs - b.mins) / 2.0;
        let centre = (b.maxs + b.mins) / 2.0;
        let (v, t) = parry3d_f64::shape::Cuboid::new(half).to_trimesh();
        let shift = Vector3::new(centre.x, centre.y, centre.z);
        (points(v).into_iter().map(|p| p + shift).collect(), t)
    };
    out.append(pose, &v, &t);
}

impl CollisionModel {
    /// Each robot body as (link index, its mesh in the link frame), in the model's body
    /// order (one per URDF collision element).
    pub fn body_meshes(&self) -> Vec<(usize, TriangleMesh)> {
        self.bodies
            .iter()
            .map(|b| {
                let mut m = TriangleMesh::default();
                add_shape(b.shape.as_ref(), &b.pose_link_shape, &mut m);
                (b.link, m)
            })
            .collect()
    }

    /// Each environment object as (name, its mesh in the root frame).
    pub fn env_meshes(&self) -> Vec<(String, TriangleMesh)> {
        self.env
            .iter()
            .map(|e| {
                let mut m = TriangleMesh::default();
                add_shape(e.shape.as_ref(), &e.pose_root_shape, &mut m);
                (e.name.clone(), m)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::{AllowedPairs, EnvObject};
    use crate::robot::Robot;

    /// The signed volume of a closed mesh (divergence theorem): checks both the extent
    /// and the outward orientation of the triangles against the shape's own volume.
    fn volume(m: &TriangleMesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.vertices[i as usize].coords);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    const URDF: &str = r#"<robot name="r">
      <link name="base"><collision><origin xyz="0 0 0.5"/><geometry><box size="0.2 0.4 1.0"/></geometry></collision></link>
      <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
        <origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <link name="arm">
        <collision><origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.6"/></geometry></collision>
        <collision><origin xyz="0.6 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
      </link>
    </robot>"#;

    #[test]
    fn meshes_have_the_shapes_volume_and_place() {
        let robot = Robot::from_urdf_str(URDF, "test.urdf").unwrap();
        let table = EnvObject::cuboid(
            "table",
            Isometry3::translation(1.0, 0.0, 0.4),
            Vector3::new(0.8, 1.2, 0.05),
        )
        .unwrap();
        let model = CollisionModel::new(&robot, &AllowedPairs::none(), vec![table]).unwrap();
        let bodies = model.body_meshes();
        assert_eq!(bodies.len(), 3);
        // The box: exact volume, centred 0.5 m up in the base frame.
        let (link, b) = &bodies[0];
        assert_eq!(robot.links()[*link].name, "base");
        assert!((volume(b) - 0.2 * 0.4 * 1.0).abs() < 1e-12, "{}", volume(b));
        let zmax = b.vertices.iter().map(|v| v.z).fold(f64::MIN, f64::max);
        assert!((zmax - 1.0).abs() < 1e-12);
        // The cylinder along the arm's x (URDF cylinders run along z, turned by rpy): a
        // 24-gon prism has volume r^2 n sin(2 pi / n) / 2 * length.
        let (_, c) = &bodies[1];
        let n = ROUND_SUBDIVISIONS as f64;
        let prism = 0.05f64.powi(2) * n * (2.0 * std::f64::consts::PI / n).sin() / 2.0 * 0.6;
        assert!(
            (volume(c) - prism).abs() < 1e-9 * prism.max(1.0),
            "{} {prism}",
            volume(c)
        );
        let xs: Vec<f64> = c.vertices.iter().map(|v| v.x).collect();
        let (x0, x1) = xs
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
        assert!(x0.abs() < 1e-9 && (x1 - 0.6).abs() < 1e-9, "{x0} {x1}");
        // The sphere: within the polygonal approximation of the ball's volume.
        let (_, s) = &bodies[2];
        let ball = 4.0 / 3.0 * std::f64::consts::PI * 0.08f64.powi(3);
        assert!(
            volume(s) > 0.9 * ball && volume(s) <= ball,
            "{} {ball}",
            volume(s)
        );
        // The table in the root frame.
        let env = model.env_meshes();
        assert_eq!(env[0].0, "table");
        assert!((volume(&env[0].1) - 0.8 * 1.2 * 0.05).abs() < 1e-12);
    }
}
