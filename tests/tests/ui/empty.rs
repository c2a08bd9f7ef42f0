fn main() {
    let _ = kinematics::seq!();
}
