kinematics::seq!(pub Plane = 3-3-1, body);

fn main() {
    let _ = Plane.omega_body(&kinematics::nalgebra::Vector3::new(0.1, 0.2, 0.3), &kinematics::nalgebra::Vector3::zeros());
}
