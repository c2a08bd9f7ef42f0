kinematics::chain!(pub Arm = "DH(theta=q1, alfa=90°)");

fn main() {}
