fn main() {
    let s = kinematics::seq!(Aircraft = 3-2-1, body);
}
