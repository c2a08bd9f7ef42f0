kinematics::seq!(pub fn = 3-2-1, body);

fn main() {}
