fn main() {
    let _ = kinematics::seq!(x-w-z, body);
}
