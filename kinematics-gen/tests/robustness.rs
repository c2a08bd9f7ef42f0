//! Hostile input never panics: arbitrary strings for the spec and formula
//! parsers, arbitrary token streams for the macro entry point, arbitrary
//! argument lists for the command line. Each either succeeds with something
//! consistent or fails with a message. `PROPTEST_CASES` raises the count.

use kinematics_gen::{Poly, Spec, cli};
use proc_macro2::{Delimiter, Group, Ident, Literal, Punct, Spacing, Span, TokenStream, TokenTree};
use proptest::prelude::*;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|c| c.parse().ok())
            .unwrap_or(512),
        ..ProptestConfig::default()
    }
}

const WORDS: [&str; 16] = [
    "body",
    "space",
    "intrinsic",
    "extrinsic",
    "bdoy",
    "Body",
    "x",
    "y",
    "z",
    "w",
    "xyz",
    "ZYX",
    "xy",
    "pub",
    "Plane",
    "fn",
];

fn token() -> impl Strategy<Value = TokenTree> {
    prop_oneof![
        (0u32..500).prop_map(|n| TokenTree::Literal(Literal::u32_unsuffixed(n))),
        (0u8..10).prop_map(|n| TokenTree::Literal(Literal::u8_suffixed(n))),
        "[a-z]{1,4}".prop_map(|s| TokenTree::Literal(Literal::string(&s))),
        prop::sample::select(&WORDS[..])
            .prop_map(|w| TokenTree::Ident(Ident::new(w, Span::call_site()))),
        prop::sample::select(&['-', ',', '=', '#', '+', '*'][..])
            .prop_map(|c| TokenTree::Punct(Punct::new(c, Spacing::Alone))),
        Just(TokenTree::Group(Group::new(
            Delimiter::Parenthesis,
            TokenStream::new()
        ))),
        Just(TokenTree::Group(Group::new(
            Delimiter::Bracket,
            "doc = \"x\"".parse().unwrap()
        ))),
    ]
}

fn spec_like() -> impl Strategy<Value = String> {
    (
        "[0-9xyzXYZw-]{0,7}",
        "[ ,]{0,2}",
        prop::sample::select(&WORDS[..]),
    )
        .prop_map(|(a, sep, f)| format!("{a}{sep}{f}"))
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn spec_strings_never_panic(s in "\\PC{0,24}") {
        let _ = s.parse::<Spec>();
    }

    #[test]
    fn spec_like_strings_parse_consistently(s in spec_like()) {
        match s.parse::<Spec>() {
            Ok(seq) => prop_assert_eq!(seq.to_string().parse::<Spec>().unwrap(), seq),
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }

    #[test]
    fn formula_strings_never_panic(s in "[SCcsdwWθωΩ\u{307}\u{308}0-9+*/^() -]{0,24}") {
        if let Ok(p) = s.parse::<Poly>() {
            // What reads must print and read back to itself.
            prop_assert_eq!(p.to_string().parse::<Poly>().unwrap(), p);
        }
    }

    #[test]
    fn token_streams_never_panic(tokens in prop::collection::vec(token(), 0..10)) {
        let input: TokenStream = tokens.into_iter().collect();
        let out = kinematics_gen::seq(input.clone()).to_string();
        // Either a valid expansion or exactly the compile errors, never silence.
        prop_assert!(!out.is_empty());
        // Without an item head, the verdict is the string parser's on the
        // same text: the macro and `Spec::from_str` read one language.
        let text = input.to_string();
        if !text.contains('=') && !text.contains('#') {
            let valid = text.parse::<Spec>().is_ok();
            prop_assert_eq!(out.contains("compile_error"), !valid, "{}", text);
        }
    }

    #[test]
    fn command_lines_never_panic(args in prop::collection::vec(prop_oneof![
        prop::sample::select(&[
            "3-2-1", "body", "zyx", "space", "--format", "latex", "c", "json", "pdf", "--quantity",
            "rates", "--matrix", "body-to-base", "--stats", "--list", "--angles", "1,2", "--help", "-x", "",
        ][..]).prop_map(str::to_owned),
        "\\PC{0,8}",
    ], 0..6)) {
        let (mut out, mut err) = (Vec::new(), Vec::new());
        let code = cli::run(std::iter::once("kinematics-gen".to_owned()).chain(args), &mut out, &mut err);
        prop_assert!(code <= 2);
        prop_assert!(code != 0 || err.is_empty(), "success with errors: {}", String::from_utf8_lossy(&err));
        prop_assert!(code == 0 || !err.is_empty(), "failure without a message");
    }
}
