//! Prints [`kernel_bits::table`] for the build it is: `cargo run --release`
//! gives the optimised table this crate's test compares with its own.

fn main() {
    let n = std::env::args()
        .nth(1)
        .map_or(Ok(kernel_bits::POINTS), |n| n.parse())
        .expect("the number of points, a positive integer");
    print!("{}", kernel_bits::table(n));
}
