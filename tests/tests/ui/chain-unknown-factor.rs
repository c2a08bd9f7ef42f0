kinematics::chain!(pub Arm = Rz(q1) Tx(0.4) rz(q2));

fn main() {}
