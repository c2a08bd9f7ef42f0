//! The `seq!` grammar, parsed token by token:
//!
//! ```text
//! seq!( [#[attr]* VIS NAME =] AXES , FRAME [,] )
//! AXES  := A - B - C     each a digit 1..3 or a letter x, y, z (any case)
//!        | xyz | ZYX     three letters in one identifier
//!        | 321           three digits in one literal
//! FRAME := body | intrinsic | space | extrinsic
//! ```
//!
//! `3-2-1` arrives as literal, `-`, literal, `-`, literal; read as an
//! expression it would be a subtraction. Local mistakes (an axis out of range,
//! a missing comma, an unknown frame) are reported here, spanned on the
//! offending token; checks across axes live in `valid`.

use crate::sequence::Frame;
use proc_macro2::{Span, TokenStream};
use syn::parse::{Parse, ParseStream, Parser};
use syn::{Attribute, Ident, LitInt, Token, Visibility};

/// One axis as written, with the span of the token it came from.
#[derive(Clone, Copy, Debug)]
pub struct Axis {
    /// 1, 2 or 3.
    pub value: u8,
    /// Where it was written.
    pub span: Span,
}

/// The optional `#[attrs] VIS NAME =` head of the item form.
#[derive(Clone)]
pub struct ItemHead {
    /// Outer attributes (e.g. docs) for the generated struct.
    pub attrs: Vec<Attribute>,
    /// Visibility of the generated struct.
    pub vis: Visibility,
    /// Name of the generated struct.
    pub name: Ident,
}

/// A parsed `seq!` invocation.
#[derive(Clone)]
pub struct SeqInput {
    /// `Some` for the item form `seq!(pub Aircraft = 3-2-1, body)`.
    pub item: Option<ItemHead>,
    /// The three axes in order of application.
    pub axes: [Axis; 3],
    /// Body- or space-fixed.
    pub frame: Frame,
    /// Where the frame was written.
    pub frame_span: Span,
}

const FRAMES: [(&str, Frame); 4] = [
    ("body", Frame::Body),
    ("intrinsic", Frame::Body),
    ("space", Frame::Space),
    ("extrinsic", Frame::Space),
];

const EXAMPLE: &str = "expected a rotation sequence such as `3-2-1, body` or `zyx, space`";

impl Parse for SeqInput {
    fn parse(input: ParseStream) -> syn::Result<SeqInput> {
        if input.is_empty() {
            return Err(input.error(EXAMPLE));
        }
        let item = parse_head(input)?;
        let axes = parse_axes(input)?;
        if input.peek(Token![-]) {
            return Err(input.error("a rotation sequence has exactly three axes"));
        }
        if input.is_empty() {
            return Err(input.error("expected `,` and a frame: `body` or `space`"));
        }
        if !input.peek(Token![,]) {
            return Err(input.error("expected `,` between the axes and the frame"));
        }
        input.parse::<Token![,]>()?;
        let (frame, frame_span) = parse_frame(input)?;
        if input.peek(Token![,]) {
            input.parse::<Token![,]>()?;
        }
        if !input.is_empty() {
            return Err(input.error("unexpected tokens after the frame"));
        }
        Ok(SeqInput {
            item,
            axes,
            frame,
            frame_span,
        })
    }
}

/// What the start of an invocation says about its form, read even when the
/// rest is malformed, so the fallback can emit a stand-in of the right shape.
pub enum Form {
    /// The item form with its head.
    Item(ItemHead),
    /// Attributes or a visibility without a usable name: an item, unnamed.
    UnnamedItem,
    /// The expression form.
    Expression,
}

/// Reads only the head of an invocation; see [`Form`].
pub fn form(tokens: TokenStream) -> Form {
    let parser = |input: ParseStream| {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        let item = !attrs.is_empty() || !matches!(vis, Visibility::Inherited);
        let named = input.peek(Ident) && input.peek2(Token![=]);
        let form = match (named, item) {
            (true, _) => Form::Item(ItemHead {
                attrs,
                vis,
                name: input.parse()?,
            }),
            (false, true) => Form::UnnamedItem,
            (false, false) => Form::Expression,
        };
        input.parse::<TokenStream>()?;
        Ok(form)
    };
    parser.parse2(tokens).unwrap_or(Form::UnnamedItem)
}

fn parse_head(input: ParseStream) -> syn::Result<Option<ItemHead>> {
    let attrs = input.call(Attribute::parse_outer)?;
    let vis: Visibility = input.parse()?;
    let named = input.peek(Ident) && input.peek2(Token![=]);
    if !named {
        if !attrs.is_empty() || !matches!(vis, Visibility::Inherited) {
            return Err(
                input.error("expected a type name and `=`, as in `pub Aircraft = 3-2-1, body`")
            );
        }
        return Ok(None);
    }
    let name: Ident = input.parse()?;
    input.parse::<Token![=]>()?;
    if input.is_empty() {
        return Err(input.error(EXAMPLE));
    }
    Ok(Some(ItemHead { attrs, vis, name }))
}

/// One axis token as written: its text, where, and whether it is a letter.
struct Raw {
    text: String,
    span: Span,
    letters: bool,
}

fn raw_axis(input: ParseStream) -> syn::Result<Raw> {
    if input.peek(LitInt) {
        let lit: LitInt = input.parse()?;
        if !lit.suffix().is_empty() {
            return Err(syn::Error::new(
                lit.span(),
                "an axis is a plain digit 1, 2 or 3, without a suffix",
            ));
        }
        Ok(Raw {
            text: lit.base10_digits().to_owned(),
            span: lit.span(),
            letters: false,
        })
    } else if input.peek(Ident) {
        let id: Ident = input.parse()?;
        Ok(Raw {
            text: id.to_string(),
            span: id.span(),
            letters: true,
        })
    } else if input.is_empty() || input.peek(Token![,]) {
        Err(input.error("expected an axis: 1, 2 or 3 (or x, y, z)"))
    } else {
        Err(input.error(EXAMPLE))
    }
}

/// Reads `A-B-C`, or three axes in one token (`xyz`, `ZYX`, `321`), then
/// checks each axis, suggesting the valid spec closest to a wrong one.
fn parse_axes(input: ParseStream) -> syn::Result<[Axis; 3]> {
    let first = raw_axis(input)?;
    let n = first.text.chars().count();
    let (chars, spans, dashed): (Vec<char>, Vec<Span>, bool) = match n {
        3 => (first.text.chars().collect(), vec![first.span; 3], false),
        1 => {
            let mut raws = vec![first];
            while raws.len() < 3 {
                if !input.peek(Token![-]) {
                    let found = raws.len();
                    return Err(input.error(format!(
                        "expected `-` and another axis: a rotation sequence has three axes, found {found}"
                    )));
                }
                input.parse::<Token![-]>()?;
                let raw = raw_axis(input)?;
                if raw.text.chars().count() != 1 {
                    return Err(syn::Error::new(raw.span, axis_message(raw.letters)));
                }
                raws.push(raw);
            }
            (
                raws.iter().flat_map(|r| r.text.chars()).collect(),
                raws.iter().map(|r| r.span).collect(),
                true,
            )
        }
        _ => {
            let what = if first.letters { "letters" } else { "digits" };
            return Err(syn::Error::new(
                first.span,
                format!(
                    "a rotation sequence has three axes, such as `3-2-1` or `zyx`; `{}` has {n} {what}",
                    first.text
                ),
            ));
        }
    };
    let mut axes = [Axis {
        value: 0,
        span: spans[0],
    }; 3];
    for (i, axis) in axes.iter_mut().enumerate() {
        let letter = chars[i].is_ascii_alphabetic();
        match axis_value(chars[i], letter) {
            Some(value) => {
                *axis = Axis {
                    value,
                    span: spans[i],
                }
            }
            None => {
                let mut message = axis_message(letter).to_owned();
                if let Some(s) = suggest_axes(&chars, i, dashed) {
                    message.push_str(&format!("; did you mean {s}?"));
                }
                return Err(syn::Error::new(spans[i], message));
            }
        }
    }
    Ok(axes)
}

/// The valid specs that differ from `chars` only at position `bad`, written as
/// the user wrote the others (case, digits or letters, dashes).
fn suggest_axes(chars: &[char], bad: usize, dashed: bool) -> Option<String> {
    let others: Vec<(usize, char)> = chars
        .iter()
        .copied()
        .enumerate()
        .filter(|(i, _)| *i != bad)
        .collect();
    let letters = others.iter().all(|(_, c)| c.is_ascii_alphabetic());
    let values: Vec<Option<u8>> = chars.iter().map(|c| axis_value(*c, letters)).collect();
    if others.iter().any(|(i, _)| values[*i].is_none()) {
        return None;
    }
    let upper = others.iter().all(|(_, c)| c.is_ascii_uppercase());
    let write = |v: u8| match (letters, upper) {
        (false, _) => char::from(b'0' + v),
        (true, false) => char::from(b'w' + v),
        (true, true) => char::from(b'W' + v),
    };
    let candidates: Vec<String> = (1..=3u8)
        .filter(|v| {
            let left = bad.checked_sub(1).and_then(|i| values[i]);
            let right = values.get(bad + 1).copied().flatten();
            left != Some(*v) && right != Some(*v)
        })
        .map(|v| {
            let spec: Vec<String> = (0..3)
                .map(|i| if i == bad { write(v) } else { chars[i] }.to_string())
                .collect();
            format!("`{}`", spec.join(if dashed { "-" } else { "" }))
        })
        .collect();
    // Three axes less at most two distinct neighbours leave at least one.
    Some(candidates.join(" or "))
}

fn axis_value(ch: char, letter: bool) -> Option<u8> {
    match (letter, ch.to_ascii_lowercase()) {
        (false, '1') | (true, 'x') => Some(1),
        (false, '2') | (true, 'y') => Some(2),
        (false, '3') | (true, 'z') => Some(3),
        _ => None,
    }
}

fn axis_message(letters: bool) -> &'static str {
    if letters {
        "axis must be x, y or z (or 1, 2, 3)"
    } else {
        "axis must be 1, 2 or 3 (or x, y, z)"
    }
}

fn parse_frame(input: ParseStream) -> syn::Result<(Frame, Span)> {
    const EXPECTED: &str = "expected `body` (or `intrinsic`) or `space` (or `extrinsic`)";
    if input.is_empty() {
        return Err(input.error(EXPECTED));
    }
    if !input.peek(Ident) {
        return Err(input.error(EXPECTED));
    }
    let id: Ident = input.parse()?;
    let word = id.to_string();
    if let Some((_, frame)) = FRAMES.iter().find(|(name, _)| *name == word) {
        return Ok((*frame, id.span()));
    }
    let message = match suggest(&word) {
        Some(name) => format!("unknown frame `{word}`: {EXPECTED}; did you mean `{name}`?"),
        None => format!("unknown frame `{word}`: {EXPECTED}"),
    };
    Err(syn::Error::new(id.span(), message))
}

/// The frame name closest to `word`, if it is a plausible misspelling.
fn suggest(word: &str) -> Option<&'static str> {
    let word = word.to_lowercase();
    FRAMES
        .iter()
        .map(|(name, _)| (edit_distance(&word, name), *name))
        .filter(|(d, name)| *d <= name.len() / 3 + 1)
        .min()
        .map(|(_, name)| name)
}

/// Levenshtein distance.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    fn parse(tokens: TokenStream) -> syn::Result<SeqInput> {
        syn::parse2(tokens)
    }

    fn axes(tokens: TokenStream) -> [u8; 3] {
        parse(tokens).unwrap().axes.map(|a| a.value)
    }

    fn error(tokens: TokenStream) -> String {
        parse(tokens).err().expect("should not parse").to_string()
    }

    #[test]
    fn every_spelling_of_axes() {
        assert_eq!(axes(quote!(3 - 2 - 1, body)), [3, 2, 1]);
        assert_eq!(axes(quote!(x - y - z, body)), [1, 2, 3]);
        assert_eq!(axes(quote!(X - Y - Z, body)), [1, 2, 3]);
        assert_eq!(axes(quote!(xyz, space)), [1, 2, 3]);
        assert_eq!(axes(quote!(ZYX, space)), [3, 2, 1]);
        assert_eq!(axes(quote!(313, space)), [3, 1, 3]);
        assert_eq!(axes(quote!(3 - 1 - 3, space,)), [3, 1, 3]);
    }

    #[test]
    fn frames_and_aliases() {
        assert_eq!(
            parse(quote!(3 - 2 - 1, intrinsic)).unwrap().frame,
            Frame::Body
        );
        assert_eq!(
            parse(quote!(3 - 2 - 1, extrinsic)).unwrap().frame,
            Frame::Space
        );
        assert_eq!(parse(quote!(3 - 2 - 1, space)).unwrap().frame, Frame::Space);
    }

    #[test]
    fn item_form() {
        let input = parse(quote!(#[doc = "x"] pub(crate) Aircraft = 3-2-1, body)).unwrap();
        let head = input.item.unwrap();
        assert_eq!(head.name, "Aircraft");
        assert_eq!(head.attrs.len(), 1);
        assert!(parse(quote!(3 - 2 - 1, body)).unwrap().item.is_none());
        assert!(
            matches!(form(quote!(pub Aircraft = 3-3-1, bdy)), Form::Item(h) if h.name == "Aircraft")
        );
        assert!(matches!(
            form(quote!(pub fn = 3-2-1, body)),
            Form::UnnamedItem
        ));
        assert!(matches!(form(quote!(3 - 2 - 1, body)), Form::Expression));
        assert!(matches!(form(quote!(zyx, body)), Form::Expression));
        assert!(matches!(
            form(quote!(Plane = 3 - 2 - 1, body)),
            Form::Item(_)
        ));
    }

    #[test]
    fn local_errors() {
        let bad_digit = "axis must be 1, 2 or 3 (or x, y, z)";
        let bad_letter = "axis must be x, y or z (or 1, 2, 3)";
        assert_eq!(
            error(quote!(3 - 4 - 1, body)),
            format!("{bad_digit}; did you mean `3-2-1`?")
        );
        assert_eq!(
            error(quote!(x - w - z, body)),
            format!("{bad_letter}; did you mean `x-y-z`?")
        );
        assert_eq!(
            error(quote!(ZYW, body)),
            format!("{bad_letter}; did you mean `ZYX` or `ZYZ`?")
        );
        assert_eq!(
            error(quote!(3 - 0 - 3, body)),
            format!("{bad_digit}; did you mean `3-1-3` or `3-2-3`?")
        );
        assert_eq!(error(quote!(x - ab - z, body)), bad_letter);
        assert_eq!(error(quote!(w - w - z, body)), bad_letter);
        assert_eq!(
            error(quote!(3 - 2, body)),
            "expected `-` and another axis: a rotation sequence has three axes, found 2"
        );
        assert_eq!(
            error(quote!(3 - 2 - 1 - 3, body)),
            "a rotation sequence has exactly three axes"
        );
        assert_eq!(
            error(quote!(xy, body)),
            "a rotation sequence has three axes, such as `3-2-1` or `zyx`; `xy` has 2 letters"
        );
        assert_eq!(
            error(quote!(3-2-1 body)),
            "expected `,` between the axes and the frame"
        );
        assert_eq!(
            error(quote!(3 - 2 - 1)),
            "unexpected end of input, expected `,` and a frame: `body` or `space`"
        );
        assert_eq!(
            error(quote!(3-2-1, body extra)),
            "unexpected tokens after the frame"
        );
        assert_eq!(
            error(quote!()),
            format!("unexpected end of input, {EXAMPLE}")
        );
        assert_eq!(
            error(quote!(3u8 - 2 - 1, body)),
            "an axis is a plain digit 1, 2 or 3, without a suffix"
        );
        assert_eq!(error(quote!("321", body)), EXAMPLE);
        assert_eq!(
            error(quote!(3 - 2 - 1, "body")),
            "expected `body` (or `intrinsic`) or `space` (or `extrinsic`)"
        );
        assert_eq!(
            error(quote!(pub 3-2-1, body)),
            "expected a type name and `=`, as in `pub Aircraft = 3-2-1, body`"
        );
    }

    #[test]
    fn frame_suggestions() {
        assert_eq!(
            error(quote!(3 - 2 - 1, bdoy)),
            "unknown frame `bdoy`: expected `body` (or `intrinsic`) or `space` (or `extrinsic`); did you mean `body`?"
        );
        assert!(error(quote!(3 - 2 - 1, Space)).ends_with("did you mean `space`?"));
        assert!(error(quote!(3 - 2 - 1, extrinsik)).ends_with("did you mean `extrinsic`?"));
        assert!(!error(quote!(3 - 2 - 1, fixed)).contains("did you mean"));
        assert!(error(quote!(3 - 2 - 1, intrnsc)).ends_with("did you mean `intrinsic`?"));
        assert_eq!(
            error(quote!(3 - 2 -, body)),
            "expected an axis: 1, 2 or 3 (or x, y, z)"
        );
    }

    #[test]
    fn edit_distances() {
        assert_eq!(edit_distance("body", "body"), 0);
        assert_eq!(edit_distance("bdoy", "body"), 2);
        assert_eq!(edit_distance("", "space"), 5);
        assert_eq!(edit_distance("spac", "space"), 1);
        assert_eq!(edit_distance("abc", ""), 3);
    }
}
