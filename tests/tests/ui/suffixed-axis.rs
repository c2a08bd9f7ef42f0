fn main() {
    let _ = kinematics::seq!(3u8-2-1, body);
}
