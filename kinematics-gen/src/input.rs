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

fn parse_axes(input: ParseStream) -> syn::Result<[Axis; 3]> {
    if let Some(axes) = compact_axes(input)? {
        return Ok(axes);
    }
    let mut axes = vec![single_axis(input)?];
    while axes.len() < 3 {
        if !input.peek(Token![-]) {
            let found = axes.len();
            return Err(input.error(format!(
                "expected `-` and another axis: a rotation sequence has three axes, found {found}"
            )));
        }
        input.parse::<Token![-]>()?;
        axes.push(single_axis(input)?);
    }
    Ok([axes[0], axes[1], axes[2]])
}

/// `xyz`, `ZYX` or `321`: three axes in one token. `None` if the next token is
/// a single axis (the dashed form).
fn compact_axes(input: ParseStream) -> syn::Result<Option<[Axis; 3]>> {
    let (text, span, letters) = if input.peek(LitInt) {
        let lit: LitInt = input.fork().parse()?;
        if !lit.suffix().is_empty() {
            return Err(syn::Error::new(
                lit.span(),
                "an axis is a plain digit 1, 2 or 3, without a suffix",
            ));
        }
        (lit.base10_digits().to_owned(), lit.span(), false)
    } else if input.peek(Ident) {
        let id: Ident = input.fork().parse()?;
        (id.to_string(), id.span(), true)
    } else {
        return Err(input.error(EXAMPLE));
    };
    let n = text.chars().count();
    if n == 1 {
        return Ok(None);
    }
    if n != 3 {
        let what = if letters { "letters" } else { "digits" };
        return Err(syn::Error::new(
            span,
            format!(
                "a rotation sequence has three axes, such as `3-2-1` or `zyx`; `{text}` has {n} {what}"
            ),
        ));
    }
    let mut axes = [Axis { value: 0, span }; 3];
    for (axis, ch) in axes.iter_mut().zip(text.chars()) {
        axis.value =
            axis_value(ch, letters).ok_or_else(|| syn::Error::new(span, axis_message(letters)))?;
    }
    if letters {
        input.parse::<Ident>()?;
    } else {
        input.parse::<LitInt>()?;
    }
    Ok(Some(axes))
}

fn single_axis(input: ParseStream) -> syn::Result<Axis> {
    let (text, span, letters) = if input.peek(LitInt) {
        let lit: LitInt = input.parse()?;
        if !lit.suffix().is_empty() {
            return Err(syn::Error::new(
                lit.span(),
                "an axis is a plain digit 1, 2 or 3, without a suffix",
            ));
        }
        (lit.base10_digits().to_owned(), lit.span(), false)
    } else if input.peek(Ident) {
        let id: Ident = input.parse()?;
        (id.to_string(), id.span(), true)
    } else if input.is_empty() || input.peek(Token![,]) {
        return Err(input.error("expected an axis: 1, 2 or 3 (or x, y, z)"));
    } else {
        return Err(input.error(axis_message(false)));
    };
    let mut chars = text.chars();
    match (chars.next(), chars.next()) {
        (Some(ch), None) => axis_value(ch, letters)
            .map(|value| Axis { value, span })
            .ok_or_else(|| syn::Error::new(span, axis_message(letters))),
        _ => Err(syn::Error::new(span, axis_message(letters))),
    }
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
        assert!(matches!(
            form(quote!(Plane = 3 - 2 - 1, body)),
            Form::Item(_)
        ));
    }

    #[test]
    fn local_errors() {
        assert_eq!(
            error(quote!(3 - 4 - 1, body)),
            "axis must be 1, 2 or 3 (or x, y, z)"
        );
        assert_eq!(
            error(quote!(x - w - z, body)),
            "axis must be x, y or z (or 1, 2, 3)"
        );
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
    }

    #[test]
    fn edit_distances() {
        assert_eq!(edit_distance("body", "body"), 0);
        assert_eq!(edit_distance("bdoy", "body"), 2);
        assert_eq!(edit_distance("", "space"), 5);
        assert_eq!(edit_distance("spac", "space"), 1);
    }
}
