//! The bindings' entry points `Sequence::__rows` and `__row`, which take a
//! quantity as data: for every quantity of every sequence the batch form
//! gives the scalar form's bits, and each shape is written in the
//! descriptor's order (checked against the typed methods).

use kinematics::nalgebra::Vector3;
use kinematics::spec::{Quantity, Shape};
use kinematics::{Sequence, Singularity};
use kinematics_tests::Rng;

/// `rows` regular rows of each input of `q` (θ2 away from the singularity).
fn inputs<T: kinematics::batch::Lanes>(
    q: Quantity,
    rows: usize,
    rng: &mut Rng,
) -> Vec<Vec<Vector3<T>>> {
    q.inputs()
        .iter()
        .map(|_| {
            (0..rows)
                .map(|_| {
                    let v = Vector3::new(
                        rng.uniform(-3.0, 3.0),
                        rng.uniform(0.3, 1.2),
                        rng.uniform(-3.0, 3.0),
                    );
                    v.map(|x| kinematics::nalgebra::convert::<f64, T>(x))
                })
                .collect()
        })
        .collect()
}

fn rows_equal_row<T: kinematics::batch::Lanes>(s: Sequence, q: Quantity, rng: &mut Rng) {
    let n = 70;
    let width = q.shape().size();
    let ins = inputs::<T>(q, n, rng);
    let slices: Vec<&[Vector3<T>]> = ins.iter().map(Vec::as_slice).collect();
    let mut batch = vec![T::zero(); n * width];
    s.__rows(q, &slices, &mut batch).unwrap();
    for i in 0..n {
        let row: Vec<Vector3<T>> = ins.iter().map(|x| x[i]).collect();
        let mut one = vec![T::zero(); width];
        s.__row(q, &row, &mut one).unwrap();
        assert_eq!(
            &batch[i * width..(i + 1) * width],
            &one[..],
            "{s} {} row {i}",
            q.name()
        );
    }
}

#[test]
fn the_batch_rows_are_the_scalar_rows_bit_for_bit() {
    let mut rng = Rng(7);
    for s in Sequence::ALL {
        for q in Quantity::ALL {
            rows_equal_row::<f64>(s, q, &mut rng);
            rows_equal_row::<f32>(s, q, &mut rng);
        }
    }
}

#[test]
fn each_shape_is_written_in_the_descriptors_order() {
    let s = Sequence::Space231;
    let (a, d) = (Vector3::new(0.3, 0.7, -1.1), Vector3::new(0.2, -0.5, 0.9));
    let row = |q: Quantity, inputs: &[Vector3<f64>]| {
        let mut o = vec![0.0; q.shape().size()];
        s.__row(q, inputs, &mut o).unwrap();
        o
    };
    let r = s.base_to_body(&a);
    let got = row(Quantity::from_name("base_to_body").unwrap(), &[a]);
    assert_eq!(
        got,
        [
            r[(0, 0)],
            r[(0, 1)],
            r[(0, 2)],
            r[(1, 0)],
            r[(1, 1)],
            r[(1, 2)],
            r[(2, 0)],
            r[(2, 1)],
            r[(2, 2)]
        ]
    );
    let rt = s.body_to_base(&a);
    let got = row(Quantity::from_name("body_to_base").unwrap(), &[a]);
    assert_eq!(got[1], rt.matrix()[(0, 1)]);
    assert_eq!(got[3], rt.matrix()[(1, 0)]);
    let q = s.quaternion(&a);
    let got = row(Quantity::from_name("quaternion").unwrap(), &[a]);
    assert_eq!(got, [q.w, q.i, q.j, q.k]);
    let p = s.body_to_base_partials(&a);
    let got = row(Quantity::from_name("body_to_base_partials").unwrap(), &[a]);
    // Matrix 3, row 2, column 1: 9·2 + 3·1 + 0.
    assert_eq!(got[21], p[2][(1, 0)]);
    assert_eq!(got[9 + 2], p[1][(0, 2)]);
    let w = s.omega_body(&a, &d);
    let got = row(Quantity::from_name("omega_body").unwrap(), &[a, d]);
    assert_eq!(got, w.as_slice());
    for q in Quantity::ALL {
        if let Shape::Vector(_) = q.shape() {
            assert_eq!(row(q, &vec![a; q.inputs().len()]).len(), 3);
        }
    }
}

#[test]
fn a_singular_row_is_an_error_in_both_forms() {
    let s = Sequence::Body321;
    let q = Quantity::from_name("rates_from_omega_body").unwrap();
    let lock = Vector3::new(0.1, std::f64::consts::FRAC_PI_2, 0.2);
    let w = Vector3::new(1.0, 2.0, 3.0);
    let mut o = [0.0; 3];
    let e: Singularity = s.__row(q, &[lock, w], &mut o).unwrap_err();
    assert_eq!(e.condition(), "cos θ2 = 0");
    let angles = vec![Vector3::new(0.1, 0.2, 0.3); 10];
    let mut angles_with_lock = angles.clone();
    angles_with_lock[7] = lock;
    let omega = vec![w; 10];
    let mut out = vec![0.0; 30];
    assert!(s.__rows(q, &[&angles, &omega], &mut out).is_ok());
    assert!(s.__rows(q, &[&angles_with_lock, &omega], &mut out).is_err());
}
