//! The formula tables printed in the references, transcribed by hand into the
//! project's notation (see the module docs of `textbook.rs`). Each entry cites
//! the file and line it comes from and states how the book's angle names map
//! onto θ1, θ2, θ3.
//!
//! References live in `/work/shared/references/`:
//! - `000_c23d9d426472ae68.txt`: Kamman, *Three-Dimensional Rigid Body
//!   Dynamics*, Vol. I, Unit 5. Passive matrices: body components =
//!   [R] · base components, so Kamman's [R] is `base_to_body`.
//! - `001_86520303b0a8ee55.txt`: Craig-style robotics notes, ch. 2. Active
//!   matrices ^A_B R whose columns are the body axes in base components, so
//!   they are `body_to_base`.
//! - `002_b651194b6d4d5dfc.txt`: robotics text, ch. 7, velocity and
//!   acceleration. Uses ^0R_3 (active, `body_to_base`) and base-frame ω.
//!
//! The strings are the book's own form (same term order, same grouping). The
//! only changes are renaming the book's angles to θ1/θ2/θ3 and writing them
//! as S/C/d/dd/w. Every string was checked in floating point, to 1e-12 at
//! random points, against the project conventions ([R] built from the simple
//! rotations, [ω_body×] = -Ṙ Rᵀ, ω_base = Rᵀ ω_body, ω̇ by differentiation).
//! The check ran outside the workspace and is not part of it.

/// One table from a reference, as strings in the engine's notation.
pub struct Table {
    /// Where it comes from: file, line numbers, equation/table number.
    pub source: &'static str,
    /// The project's spec, e.g. "1-2-3 body" or "1-2-3 space".
    pub spec: &'static str,
    /// Row-major [R] (base_to_body), if the reference prints it in that convention.
    pub base_to_body: Option<[[&'static str; 3]; 3]>,
    /// Row-major ^A_B R (body_to_base), if the reference prints it in that convention.
    pub body_to_base: Option<[[&'static str; 3]; 3]>,
    pub omega_body: Option<[&'static str; 3]>,
    pub omega_base: Option<[&'static str; 3]>,
    pub rates_from_omega_body: Option<[&'static str; 3]>,
    pub rates_from_omega_base: Option<[&'static str; 3]>,
    pub omega_dot_body: Option<[&'static str; 3]>,
    pub omega_dot_base: Option<[&'static str; 3]>,
}

pub const TABLES: &[Table] = &[
    // 000_c23d9d426472ae68.txt:88, 139-141, 147-149. Kamman, body-fixed 1-2-3 sequence
    // (section "General Orientations" and "Angular Velocity and Orientation Angles").
    // The book already uses θ1, θ2, θ3 in order of application, so no renaming.
    // Line 88:      [R] = [R3][R2][R1] (base_to_body).
    // Lines 139-141: ω1 = θ̇1 C2 C3 + θ̇2 S3, ω2 = -θ̇1 C2 S3 + θ̇2 C3, ω3 = θ̇1 S2 + θ̇3.
    // Lines 147-149: θ̇1 = (ω1 C3 - ω2 S3)/C2, θ̇2 = ω1 S3 + ω2 C3,
    //                θ̇3 = ω3 - S2 (ω1 C3 - ω2 S3)/C2.
    // The converted text is clean here. The book says the base-fixed components
    // can be found "by a similar process" (line 152) but does not print them.
    Table {
        source: "000_c23d9d426472ae68.txt:88 ([R]), :139-141 (omega), :147-149 (kinematic equations); Kamman Unit 5, body-fixed 1-2-3",
        spec: "1-2-3 body",
        base_to_body: Some([
            ["C2C3", "C1S3 + S1S2C3", "S1S3 - C1S2C3"],
            ["-C2S3", "C1C3 - S1S2S3", "S1C3 + C1S2S3"],
            ["S2", "-S1C2", "C1C2"],
        ]),
        body_to_base: None,
        omega_body: Some(["d1C2C3 + d2S3", "-d1C2S3 + d2C3", "d1S2 + d3"]),
        omega_base: None,
        rates_from_omega_body: Some([
            "(w1C3 - w2S3)/C2",
            "w1S3 + w2C3",
            "w3 - S2*(w1C3 - w2S3)/C2",
        ]),
        rates_from_omega_base: None,
        omega_dot_body: None,
        omega_dot_base: None,
    },
    // 000_c23d9d426472ae68.txt:169, 188, 196, 205. Kamman Example 1 (column C, arm M,
    // disk D). Line 169: θ1 is a "2" rotation (R→C), θ2 a "1" rotation (C→M) and θ3 a "3"
    // rotation (M→D), so this is body 2-1-3 with the book's θ1, θ2, θ3 unchanged.
    // Line 188: the last matrix, [R] = [R3][R2][R1] (base_to_body, {d} = [R]{i,j,k}).
    // Line 196: ω1 = θ̇1 C2 S3 + θ̇2 C3, ω2 = θ̇1 C2 C3 - θ̇2 S3, ω3 = θ̇3 - θ̇1 S2 (d_i components).
    // Line 205: ω̇1, ω̇2, ω̇3, copied term by term.
    // Garbling: cosmetic only. Line 192 writes ^Rω_F + ^Fω_M where the column frame is
    // C, and line 201 lost the frame superscripts on the two derivatives. Neither touches
    // a formula transcribed here.
    Table {
        source: "000_c23d9d426472ae68.txt:188 ([R]), :196 (omega), :205 (omega dot); Kamman Unit 5, Example 1, body-fixed 2-1-3",
        spec: "2-1-3 body",
        base_to_body: Some([
            ["S1S2S3 + C1C3", "C2S3", "C1S2S3 - S1C3"],
            ["S1S2C3 - C1S3", "C2C3", "C1S2C3 + S1S3"],
            ["S1C2", "-S2", "C1C2"],
        ]),
        body_to_base: None,
        omega_body: Some(["d1C2S3 + d2C3", "d1C2C3 - d2S3", "d3 - d1S2"]),
        omega_base: None,
        rates_from_omega_body: None,
        rates_from_omega_base: None,
        omega_dot_body: Some([
            "dd1C2S3 - d1d2S2S3 + d1d3C2C3 + dd2C3 - d2d3S3",
            "dd1C2C3 - d1d2S2C3 - d1d3C2S3 - dd2S3 - d2d3C3",
            "dd3 - dd1S2 - d1d2C2",
        ]),
        omega_dot_base: None,
    },
    // 000_c23d9d426472ae68.txt:209, 232, 240, 248. Kamman Example 2 (aircraft), body-fixed
    // 3-2-1. Angle mapping: ψ (yaw, the "3" rotation) = θ1, θ (pitch, "2") = θ2,
    // φ (roll, "1") = θ3.
    // Line 232: [R] = [R3][R2][R1] = [[CψCθ, SψCθ, -Sθ], [CψSθSφ - SψCφ, SψSθSφ + CψCφ, CθSφ],
    //           [CψSθCφ + SψSφ, SψSθCφ - CψSφ, CθCφ]] (base_to_body).
    // Line 240: ω1 = φ̇ - ψ̇Sθ, ω2 = θ̇Cφ + ψ̇CθSφ, ω3 = -θ̇Sφ + ψ̇CθCφ (b_i components).
    // Line 248: ω̇1 = φ̈ - ψ̈Sθ - ψ̇θ̇Cθ, ω̇2 and ω̇3 copied term by term.
    // Garbling: line 213 says "express vector results in frame D" where the body frame
    // is B (a copy-paste slip in the book). The formulas are clean.
    Table {
        source: "000_c23d9d426472ae68.txt:232 ([R]), :240 (omega), :248 (omega dot); Kamman Unit 5, Example 2, body-fixed 3-2-1 (psi, theta, phi)",
        spec: "3-2-1 body",
        base_to_body: Some([
            ["C1C2", "S1C2", "-S2"],
            ["C1S2S3 - S1C3", "S1S2S3 + C1C3", "C2S3"],
            ["C1S2C3 + S1S3", "S1S2C3 - C1S3", "C2C3"],
        ]),
        body_to_base: None,
        omega_body: Some(["d3 - d1S2", "d2C3 + d1C2S3", "-d2S3 + d1C2C3"]),
        omega_base: None,
        rates_from_omega_body: None,
        rates_from_omega_base: None,
        omega_dot_body: Some([
            "dd3 - dd1S2 - d1d2C2",
            "dd2C3 - d2d3S3 + dd1C2S3 - d1d2S2S3 + d1d3C2C3",
            "-dd2S3 - d2d3C3 + dd1C2C3 - d1d2S2C3 - d1d3C2S3",
        ]),
        omega_dot_base: None,
    },
    // 000_c23d9d426472ae68.txt:261, 270, 272, 274. Kamman Exercise 5.1 (end-effector E).
    // Line 261 says it is a body-fixed 2-3-1 sequence in (θ1, θ2, θ3), so no renaming.
    // The exercise prints its answers (line 269 "Answers:"), so they are transcribed as printed:
    // line 270 [R] (base_to_body, relating e_i to N_i), line 272 ω (e_i components)
    // ⇒ θ̇ (the inverse), line 274 ω̇.
    // Garbling: none found.
    Table {
        source: "000_c23d9d426472ae68.txt:270 ([R]), :272 (omega and its inverse), :274 (omega dot); Kamman Unit 5, Exercise 5.1 answers, body-fixed 2-3-1",
        spec: "2-3-1 body",
        base_to_body: Some([
            ["C1C2", "S2", "-S1C2"],
            ["S1S3 - C1S2C3", "C2C3", "C1S3 + S1S2C3"],
            ["S1C3 + C1S2S3", "-C2S3", "C1C3 - S1S2S3"],
        ]),
        body_to_base: None,
        omega_body: Some(["d3 + d1S2", "d2S3 + d1C2C3", "d2C3 - d1C2S3"]),
        omega_base: None,
        rates_from_omega_body: Some([
            "(w2C3 - w3S3)/C2",
            "w2S3 + w3C3",
            "w1 + S2*(w3S3 - w2C3)/C2",
        ]),
        rates_from_omega_base: None,
        omega_dot_body: Some([
            "dd3 + dd1S2 + d1d2C2",
            "dd2S3 + d2d3C3 + dd1C2C3 - d1d2S2C3 - d1d3C2S3",
            "dd2C3 - d2d3S3 - dd1C2S3 + d1d2S2S3 - d1d3C2C3",
        ]),
        omega_dot_base: None,
    },
    // 000_c23d9d426472ae68.txt:276, 282, 284, 286. Kamman Exercise 5.2 (3-D double
    // pendulum). Each link i uses a body-fixed 3-1-3 sequence (line 276). The book writes
    // the angles θ_i1, θ_i2, θ_i3 (S_i1, C_i2, ω_i1, ...). The link index i is dropped here:
    // θ_ij = θj and ω_ij = ωj. The answers are printed: line 282 [R_i] (base_to_body),
    // line 284 ω ⇒ θ̇ (the inverse, singular at S2 = 0), line 286 ω̇.
    // Garbling: none found. The [R_i] answer is inline LaTeX on line 282, but it is complete.
    Table {
        source: "000_c23d9d426472ae68.txt:282 ([R_i]), :284 (omega and its inverse), :286 (omega dot); Kamman Unit 5, Exercise 5.2 answers, body-fixed 3-1-3 (theta_i1, theta_i2, theta_i3)",
        spec: "3-1-3 body",
        base_to_body: Some([
            ["C1C3 - S1C2S3", "S1C3 + C1C2S3", "S2S3"],
            ["-C1S3 - S1C2C3", "-S1S3 + C1C2C3", "S2C3"],
            ["S1S2", "-C1S2", "C2"],
        ]),
        body_to_base: None,
        omega_body: Some(["d1S2S3 + d2C3", "d1S2C3 - d2S3", "d3 + d1C2"]),
        omega_base: None,
        rates_from_omega_body: Some([
            "(w1S3 + w2C3)/S2",
            "w1C3 - w2S3",
            "w3 - C2*(w1S3 + w2C3)/S2",
        ]),
        rates_from_omega_base: None,
        omega_dot_body: Some([
            "dd1S2S3 + d1d2C2S3 + d1d3S2C3 + dd2C3 - d2d3S3",
            "dd1S2C3 + d1d2C2C3 - d1d3S2S3 - dd2S3 - d2d3C3",
            "dd3 + dd1C2 - d1d2S2",
        ]),
        omega_dot_base: None,
    },
    // 001_86520303b0a8ee55.txt:408-431, 453. "X-Y-Z FIXED ANGLES": rotate {B} about x̂_A by
    // γ, then about ŷ_A by β, then about ẑ_A by α, all about the fixed axes of {A}
    // (lines 419-423). ^A_B R_xyz(γ,β,α) = R_z(α) R_y(β) R_x(γ) (line 431), with active
    // simple rotations. In project terms this is space 1-2-3 with γ = θ1, β = θ2,
    // α = θ3: [R] = X(θ1) Y(θ2) Z(θ3), and ^A_B R = [R]ᵀ (body_to_base).
    // Line 453: [[cαcβ, cαsβsγ - sαcγ, cαsβcγ + sαsγ], [sαcβ, sαsβsγ + cαcγ, sαsβcγ - cαsγ],
    //            [-sβ, cβsγ, cβcγ]].
    // Garbling: the conversion prints this matrix ten times (lines 453-471). Only line 453
    // is complete; it is used here and checks out numerically. The nine copies on lines
    // 455-471 all lost row 2. Lines 465-471 also mangle row 1 entries 2 and 3: they give
    // "cαsβsγ + cαcγ" (467: "+ sαcγ") and "sαsβcγ - cαsγ", which are row-2 entries and
    // sign slips. They were ignored. Also lost in conversion: the equation number, which
    // line 473 cites as (2.65); the closing "]" of R_xyz on line 453; R_y(β) from the
    // figure caption on line 415; and "=" printed as "-" on line 431 and throughout 001.
    // The β, α, γ extraction on lines 475-479 (2.66) agrees with this matrix.
    Table {
        source: "001_86520303b0a8ee55.txt:453 (X-Y-Z fixed angles, eq. 2.65 as cited on line 473; definition lines 419-431)",
        spec: "1-2-3 space",
        base_to_body: None,
        body_to_base: Some([
            ["C3C2", "C3S2S1 - S3C1", "C3S2C1 + S3S1"],
            ["S3C2", "S3S2S1 + C3C1", "S3S2C1 - C3S1"],
            ["-S2", "C2S1", "C2C1"],
        ]),
        omega_body: None,
        omega_base: None,
        rates_from_omega_body: None,
        rates_from_omega_base: None,
        omega_dot_body: None,
        omega_dot_base: None,
    },
    // 001_86520303b0a8ee55.txt:484-500, 521. "Z-Y-X EULER ANGLES": start with {B}
    // coincident with {A}, rotate about ẑ_B by α, then about ŷ_B by β, then about x̂_B
    // by γ. ^A_B R_zyx = R_z(α) R_y(β) R_x(γ) (line 500; eq. 2.70 at lines 504-519).
    // In project terms this is body 3-2-1 with α = θ1, β = θ2, γ = θ3, and ^A_B R = [R]ᵀ
    // (body_to_base).
    // Line 521 (eq. 2.71) gives the same matrix as line 453 in the book's letters.
    // Garbling: the angle name α was lost on line 488 ("by an angle as shown"), and the
    // third list item lost its "3)". The matrix on line 521 is clean.
    Table {
        source: "001_86520303b0a8ee55.txt:521 (Z-Y-X Euler angles, eq. 2.71; definition lines 486-500, eq. 2.70)",
        spec: "3-2-1 body",
        base_to_body: None,
        body_to_base: Some([
            ["C1C2", "C1S2S3 - S1C3", "C1S2C3 + S1S3"],
            ["S1C2", "S1S2S3 + C1C3", "S1S2C3 - C1S3"],
            ["-S2", "C2S3", "C2C3"],
        ]),
        omega_body: None,
        omega_base: None,
        rates_from_omega_body: None,
        rates_from_omega_base: None,
        omega_dot_body: None,
        omega_dot_base: None,
    },
    // 001_86520303b0a8ee55.txt:524-532 (eq. 2.72). "Z-Y-Z EULER ANGLES": the book prints
    // only "the final expression". Following the Z-Y-X section, it is α about ẑ_B,
    // then β about the new ŷ_B, then γ about the new ẑ_B: ^A_B R = R_z(α) R_y(β) R_z(γ).
    // In project terms this is body 3-2-3 with α = θ1, β = θ2, γ = θ3 (body_to_base).
    // The extraction formulas on lines 536-540 (2.74) confirm the mapping:
    // α from r13 and r23, γ from r32 and -r31.
    // Garbling: entry r11 on line 529 reads "α c β c γ - s α s γ". The leading "c" of cα
    // was lost. It was reconstructed as cαcβcγ - sαsγ, the only reading that makes the
    // matrix R_z(α) R_y(β) R_z(γ) (checked numerically). The other eight entries are as printed.
    Table {
        source: "001_86520303b0a8ee55.txt:529-531 (Z-Y-Z Euler angles, eq. 2.72; r11 reconstructed, see comment)",
        spec: "3-2-3 body",
        base_to_body: None,
        body_to_base: Some([
            ["C1C2C3 - S1S3", "-C1C2S3 - S1C3", "C1S2"],
            ["S1C2C3 + C1S3", "-S1C2S3 + C1C3", "S1S2"],
            ["-S2C3", "S2S3", "C2"],
        ]),
        omega_body: None,
        omega_base: None,
        rates_from_omega_body: None,
        rates_from_omega_base: None,
        omega_dot_body: None,
        omega_dot_base: None,
    },
    // 002_b651194b6d4d5dfc.txt:323-349, 398-414. ZYZ Euler angles (section 7.2.4), with
    // R = R_z(φ) R_y(θ) R_z(ψ) = ^0R_3 (active, lines 325-331). In project terms this is
    // body 3-2-3 with φ = θ1, θ = θ2, ψ = θ3. ^0ω is in base (frame 0) components.
    // omega_base, lines 345/349 (eqs. 7.54, 7.55): ^0ω = Ω_zyz [φ̇ θ̇ ψ̇]ᵀ with
    //   Ω_zyz = [[0, -sφ, cφsθ], [0, cφ, sφsθ], [1, 0, cθ]], written out row by row with the
    //   zero entries left out.
    // omega_dot_base, section 7.2.6, line 414:
    //   ^0ω̇_03 = φ̈ ⁰z0 + θ̈ ⁰y1 - θ̇φ̇ ⁰x1 + ψ̈ ⁰z2 + ψ̇ (sθ ⁰y1 + θ̇ ⁰x2).
    //   Garbling/typo: the last bracket is missing a φ̇. The book's own previous step (line
    //   406) has ψ̇(φ̇ ⁰z0 + θ̇ ⁰y1) × ⁰z2, and line 410 gives ⁰z0 × ⁰z2 = sθ ⁰y1, so the
    //   bracket must be (φ̇ sθ ⁰y1 + θ̇ ⁰x2). As printed, "sθ ⁰y1" would also be off by a
    //   factor of a rate. Used: ψ̇ (φ̇ sθ ⁰y1 + θ̇ ⁰x2), which checks out numerically; the
    //   printed form does not.
    //   The book keeps this as a vector sum. The components come from the book's own columns
    //   ⁰z0 = (0,0,1), ⁰y1 = (-sφ, cφ, 0) (7.52) and ⁰z2 = (cφsθ, sφsθ, cθ) (7.53), plus
    //   ⁰x1 = R_z(φ) x̂ = (cφ, sφ, 0) and ⁰x2 = R_z(φ) R_y(θ) x̂ = (cφcθ, sφcθ, -sθ). Those two
    //   are not printed, but they are formed the same way as 7.52 and 7.53. Term order
    //   follows line 414.
    // The inverse Ω_zyz⁻¹ (7.56) is only named, never written out, so rates_from_omega_base is None.
    // The matrix R itself is printed only as the product R_z(φ) R_y(θ) R_z(ψ), not
    // multiplied out, so no matrix field here (see the 001 Z-Y-Z entry above).
    Table {
        source: "002_b651194b6d4d5dfc.txt:345-349 (Omega_zyz, eqs. 7.54-7.55), :414 (Euler angle accelerations, sec. 7.2.6, missing phi-dot restored from line 406)",
        spec: "3-2-3 body",
        base_to_body: None,
        body_to_base: None,
        omega_body: None,
        omega_base: Some(["-S1d2 + C1S2d3", "C1d2 + S1S2d3", "d1 + C2d3"]),
        rates_from_omega_body: None,
        rates_from_omega_base: None,
        omega_dot_body: None,
        omega_dot_base: Some([
            "-dd2S1 - d2d1C1 + dd3C1S2 + d3*(-d1S2S1 + d2C1C2)",
            "dd2C1 - d2d1S1 + dd3S1S2 + d3*(d1S2C1 + d2S1C2)",
            "dd1 + dd3C2 + d3*(-d2S2)",
        ]),
    },
];
