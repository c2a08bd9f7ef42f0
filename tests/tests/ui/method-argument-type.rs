// A generated method called with the wrong argument type: the error names
// the expected type, and its note points at the `seq!` call that defines it.
kinematics::seq!(pub Aircraft = 3-2-1, body);

fn main() {
    let _ = Aircraft.base_to_body(&[0.1, 0.2, 0.3]);
}
