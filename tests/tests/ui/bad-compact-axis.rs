fn main() {
    let _ = kinematics::seq!(zyw, body);
}
