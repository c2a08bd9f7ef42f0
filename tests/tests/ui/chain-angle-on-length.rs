kinematics::chain!(pub Arm = Rz(q1) Tx(90 deg));

fn main() {}
