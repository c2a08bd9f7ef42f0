//! The macro's error surface: each malformed spec in `ui/` must fail with
//! exactly the reviewed message in its `.stderr`, spanned on the offending
//! token, and with no cascade of follow-on errors.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
