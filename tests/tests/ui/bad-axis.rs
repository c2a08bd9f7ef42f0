fn main() {
    let s = kinematics::seq!(3-4-1, body);
    let _ = s.base_to_body(&kinematics::nalgebra::Vector3::new(0.1, 0.2, 0.3));
}
