//! The angles from the matrix (the runtime's `angles_from_base_to_body`):
//! which entries of `[R]` give each angle back, found by
//! matching the symbolic matrix, so that every sequence gets its own closed
//! form rather than a table copied from a book.
//!
//! The recipe works for all 24 sequences in three steps, with `F = cos θ2`
//! (asymmetric sequences, θ2 in [−π/2, π/2]) or `F = sin θ2` (symmetric ones,
//! θ2 in [0, π]), so that `F ≥ 0`:
//!
//! 1. one line of `[R]` holds `±F·S3` and `±F·C3`: `F` is their `hypot` and
//!    `θ3 = atan2(F·S3, F·C3)`;
//! 2. the same line holds `±S2` (or `±C2`): `θ2 = atan2` of it against `F`,
//!    which stays accurate at the singularity, unlike `asin` or `acos` of an
//!    entry;
//! 3. undoing the θ3 rotation (`R_C(θ3)ᵀ [R]` for body sequences, `[R]
//!    R_C(θ3)ᵀ` for space ones) leaves a matrix with `±S1` and `±C1` as
//!    entries: `θ1 = atan2` of those two combinations of entries. Because θ1
//!    is read after θ3 is removed, it absorbs any error of θ3, and the angles
//!    rebuild the matrix to rounding even next to gimbal lock.
//!
//! At gimbal lock `F` vanishes, θ3 = 0 and θ1 carries the whole rotation.

use crate::model::{base_to_body, simple_rotation};
use crate::poly::{Index, Mono, Poly, PolyMatrix, Var};
use crate::simplify::equivalent;
use kinematics_spec::Frame;
use kinematics_spec::Spec;

/// `sign · R[row][col]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Entry {
    /// 0-based row of `[R]`.
    pub row: usize,
    /// 0-based column of `[R]`.
    pub col: usize,
    /// +1 or −1.
    pub sign: i64,
}

/// `coefficient · R[row][col]`, one term of a combination of entries; the
/// coefficient is `±1`, `±S3` or `±C3`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Term {
    /// A signed monomial in θ3, or a constant.
    pub coefficient: Poly,
    /// The entry of `[R]` it multiplies.
    pub entry: Entry,
}

/// How to read the angles off `[R]` (base_to_body).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Recipe {
    /// Equals `S2` (asymmetric) or `C2` (symmetric).
    pub middle: Entry,
    /// Equal `F·S3` and `F·C3`.
    pub last: [Entry; 2],
    /// Sums equal to `S1` and `C1`.
    pub first: [Vec<Term>; 2],
}

impl Recipe {
    /// Finds the recipe of `seq` in its symbolic `[R]`.
    pub fn new(seq: &Spec) -> Recipe {
        let r = base_to_body(seq);
        let f = Var::factor(seq.singular_factor());
        let middle_value = Var::cofactor(seq.singular_factor());
        let target = |mono: Mono| Poly::term(mono, 1);
        let fs3 = target(Mono::var(f).times(&Mono::var(Var::sin(2))));
        let fc3 = target(Mono::var(f).times(&Mono::var(Var::cos(2))));
        let last = [find(&r, &fs3), find(&r, &fc3)];
        let middle = find(&r, &target(Mono::var(middle_value)));
        let undone = undo_last(seq, &r);
        let first = [Var::sin(0), Var::cos(0)].map(|v| {
            let e = find(&undone.values, &Poly::var(v));
            undone.terms[e.row][e.col]
                .iter()
                .map(|t| Term {
                    coefficient: &t.coefficient * &Poly::constant(e.sign),
                    entry: t.entry,
                })
                .collect()
        });
        Recipe {
            middle,
            last,
            first,
        }
    }
}

/// The matrix with the θ3 rotation undone, both as values in the angles and
/// as combinations of entries of `[R]`.
struct Undone {
    values: PolyMatrix,
    terms: [[Vec<Term>; 3]; 3],
}

// i, j, k index both matrices, in a pattern that depends on the frame.
#[allow(clippy::needless_range_loop)]
fn undo_last(seq: &Spec, r: &PolyMatrix) -> Undone {
    let rc = simple_rotation(seq.axes()[2], Index::new(2));
    let mut values: PolyMatrix = Default::default();
    let mut terms: [[Vec<Term>; 3]; 3] = Default::default();
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                let (coefficient, row, col) = match seq.frame() {
                    Frame::Body => (&rc[k][i], k, j),
                    Frame::Space => (&rc[j][k], i, k),
                };
                if coefficient.is_zero() {
                    continue;
                }
                values[i][j] = &values[i][j] + &(coefficient * &r[row][col]);
                terms[i][j].push(Term {
                    coefficient: coefficient.clone(),
                    entry: Entry { row, col, sign: 1 },
                });
            }
        }
    }
    Undone { values, terms }
}

/// The first entry (row-major) equal to `±value`.
///
/// # Panics
/// If there is none: every sequence has one, which the tests check for all 24.
fn find(m: &PolyMatrix, value: &Poly) -> Entry {
    for (row, line) in m.iter().enumerate() {
        for (col, e) in line.iter().enumerate() {
            for sign in [1, -1] {
                if equivalent(&(e * &Poly::constant(sign)), value) {
                    return Entry { row, col, sign };
                }
            }
        }
    }
    panic!("no entry equals ±{value}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(r: &PolyMatrix, e: Entry) -> Poly {
        &r[e.row][e.col] * &Poly::constant(e.sign)
    }

    fn p(s: &str) -> Poly {
        s.parse().unwrap()
    }

    /// Every piece of every recipe equals what it claims, symbolically.
    #[test]
    fn recipes_read_back_their_angles() {
        for seq in Spec::all() {
            let r = base_to_body(&seq);
            let recipe = Recipe::new(&seq);
            let (f, m) = if seq.is_symmetric() {
                ("S2", "C2")
            } else {
                ("C2", "S2")
            };
            assert!(equivalent(&entry(&r, recipe.middle), &p(m)), "{seq}");
            assert!(
                equivalent(&entry(&r, recipe.last[0]), &p(&format!("{f}S3"))),
                "{seq}"
            );
            assert!(
                equivalent(&entry(&r, recipe.last[1]), &p(&format!("{f}C3"))),
                "{seq}"
            );
            for (terms, want) in recipe.first.iter().zip(["S1", "C1"]) {
                let sum = terms.iter().fold(Poly::zero(), |acc, t| {
                    &acc + &(&t.coefficient * &entry(&r, t.entry))
                });
                assert!(equivalent(&sum, &p(want)), "{seq} {want}: {sum}");
            }
        }
    }

    /// A combination's entries are unsigned: the sign `find` gives an entry
    /// of the undone matrix goes into each term's coefficient. (The
    /// printers still read an entry's sign, which a `Term` may carry.)
    #[test]
    fn the_combinations_entries_are_unsigned() {
        for seq in Spec::all() {
            for t in Recipe::new(&seq).first.iter().flatten() {
                assert_eq!(t.entry.sign, 1, "{seq}");
            }
        }
    }

    /// Body 3-2-1 against the textbook: Craig's (2.66) reads β from r31 and
    /// r11, r21 of the active matrix, that is from R13 and R11, R12 of `[R]`;
    /// the recipe reads θ3 from R23, R33 and θ2 from R13.
    #[test]
    fn body_321_uses_the_textbook_entries() {
        let recipe = Recipe::new(&Spec::new([3, 2, 1], Frame::Body).unwrap());
        assert_eq!(
            recipe.middle,
            Entry {
                row: 0,
                col: 2,
                sign: -1
            }
        );
        assert_eq!(
            recipe.last.map(|e| (e.row, e.col, e.sign)),
            [(1, 2, 1), (2, 2, 1)]
        );
    }
}
