fn main() {
    let _ = kinematics::seq!(3-2, body);
}
