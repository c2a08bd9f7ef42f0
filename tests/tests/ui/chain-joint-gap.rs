kinematics::chain!(pub Arm = Rz(q1) Tx(0.4) Rz(q3) Tx(0.3));

fn main() {}
