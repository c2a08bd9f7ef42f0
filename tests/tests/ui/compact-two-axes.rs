fn main() {
    let _ = kinematics::seq!(zy, body);
}
