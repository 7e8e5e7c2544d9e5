//! The number grammar of docs/format.md ("Numbers"), read exactly from text.
//!
//! ```text
//! expr   := term (('+' | '-') term)*
//! term   := unary (('*' | '/') unary)*
//! unary  := ('+' | '-') unary | atom
//! atom   := decimal | 'sqrt' '(' expr ')' | '(' expr ')'
//! decimal:= digits ['.' digits] [('e'|'E') ['+'|'-'] digits]  (also '.5' and '5.')
//! ```
//! `sqrt` takes a nonnegative rational; √(p/q) = √(pq)/q is reduced to s√d with d
//! square-free, so `sqrt(12)` is `2*sqrt(3)` and `sqrt(4)` is `2`. All roots in one number
//! must share d. Limits keep adversarial text from running away: see the constants.
//!
//! [`parse_number`] reads a number of an input file; [`parse_value`] reads back a value that
//! polybound printed (a report, a certificate), which may be far longer than any input
//! number, since it was computed from them.

use crate::Quadratic;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Pow, Signed, ToPrimitive, Zero};
use std::fmt;

/// Longest number text accepted (characters).
pub const MAX_NUMBER_CHARS: usize = 200;
/// Largest |exponent| in scientific notation.
pub const MAX_EXPONENT: i64 = 400;
/// Largest integer under a square root (after clearing its denominator).
pub const MAX_RADICAND: u64 = 1_000_000_000_000;
/// Largest exact value of an input number, and of every step on the way to it, in bits
/// (numerators and denominators together, [`OrderedField::bit_size`]): 4096 bits hold every
/// single literal the other limits allow (`1.23…e-400` with 190 digits is ≈ 2600 bits), but
/// not a product of many (`1e400*1e400*…`), whose size exact arithmetic would pay for at
/// every step of the engine.
///
/// [`OrderedField::bit_size`]: crate::OrderedField::bit_size
pub const MAX_NUMBER_BITS: u64 = 4096;
/// Longest printed value [`parse_value`] reads back (characters).
pub const MAX_VALUE_CHARS: usize = 100_000;
/// Largest value [`parse_value`] reads back, in bits (what 100 000 decimal digits hold).
pub const MAX_VALUE_BITS: u64 = 340_000;

/// What one call may read: input numbers are small, printed values may be long.
#[derive(Clone, Copy)]
struct Limits {
    chars: usize,
    bits: u64,
}

const INPUT: Limits = Limits {
    chars: MAX_NUMBER_CHARS,
    bits: MAX_NUMBER_BITS,
};
const PRINTED: Limits = Limits {
    chars: MAX_VALUE_CHARS,
    bits: MAX_VALUE_BITS,
};

/// A parsed number and the radicand it used, if any.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParsedNumber {
    pub value: Quadratic,
    /// d of the square root that appeared in the text (even when it cancelled, e.g. `sqrt(2)-sqrt(2)`).
    pub radicand: Option<u64>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NumberError {
    /// Byte offset in the text where the problem is.
    pub at: usize,
    pub message: String,
}

impl fmt::Display for NumberError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (at character {})", self.message, self.at + 1)
    }
}
impl std::error::Error for NumberError {}

/// Parses one exact number of an input file from its text (within the input limits).
pub fn parse_number(text: &str) -> Result<ParsedNumber, NumberError> {
    parse_within(text, INPUT)
}

/// Reads back a value in the grammar that polybound printed (reports, certificates): the
/// same grammar as [`parse_number`], with the longer limits [`MAX_VALUE_CHARS`] and
/// [`MAX_VALUE_BITS`], since a computed value can be longer than any input number.
pub fn parse_value(text: &str) -> Result<ParsedNumber, NumberError> {
    parse_within(text, PRINTED)
}

fn parse_within(text: &str, limits: Limits) -> Result<ParsedNumber, NumberError> {
    // Bytes bound characters from above: count characters only when the bytes exceed.
    if text.len() > limits.chars && text.chars().count() > limits.chars {
        return Err(NumberError {
            at: 0,
            message: format!(
                "number is {} characters long; the limit is {}",
                text.chars().count(),
                limits.chars
            ),
        });
    }
    let mut p = Parser {
        s: text.as_bytes(),
        i: 0,
        radicand: None,
        max_bits: limits.bits,
    };
    p.skip_ws();
    if p.i == p.s.len() {
        return Err(p.err("empty number"));
    }
    let value = p.expr(0)?;
    p.skip_ws();
    if p.i != p.s.len() {
        return Err(p.err(&format!("unexpected `{}`", p.rest_char())));
    }
    Ok(ParsedNumber {
        value,
        radicand: p.radicand,
    })
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
    radicand: Option<u64>,
    max_bits: u64,
}

const MAX_DEPTH: usize = 32;

impl Parser<'_> {
    fn err(&self, m: &str) -> NumberError {
        NumberError {
            at: self.i,
            message: m.to_string(),
        }
    }
    /// `v`, if its exact size is within the limit (checked after every step, so that no
    /// intermediate value grows beyond twice the limit).
    fn sized(&self, v: Quadratic, at: usize) -> Result<Quadratic, NumberError> {
        let bits = crate::OrderedField::bit_size(&v);
        if bits > self.max_bits {
            return Err(NumberError {
                at,
                message: format!(
                    "the exact value needs {bits} bits; the limit is {} (about {} decimal digits)",
                    self.max_bits,
                    self.max_bits * 3 / 10
                ),
            });
        }
        Ok(v)
    }
    /// The next character, for a message: escaped when it is a control character, so that
    /// the message stays on one line.
    fn rest_char(&self) -> String {
        let c = std::str::from_utf8(&self.s[self.i..])
            .ok()
            .and_then(|r| r.chars().next())
            .unwrap_or('?');
        if c.is_control() {
            c.escape_debug().collect()
        } else {
            c.to_string()
        }
    }
    fn skip_ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i] == b' ' {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.skip_ws();
        self.s.get(self.i).copied()
    }

    fn expr(&mut self, depth: usize) -> Result<Quadratic, NumberError> {
        if depth > MAX_DEPTH {
            return Err(self.err("expression nested too deeply"));
        }
        let mut v = self.term(depth)?;
        while let Some(c @ (b'+' | b'-')) = self.peek() {
            let at = self.i;
            self.i += 1;
            let t = self.term(depth)?;
            v = self.sized(if c == b'+' { v + t } else { v - t }, at)?;
        }
        Ok(v)
    }

    fn term(&mut self, depth: usize) -> Result<Quadratic, NumberError> {
        let mut v = self.unary(depth)?;
        while let Some(c @ (b'*' | b'/')) = self.peek() {
            self.i += 1;
            let at = self.i;
            let t = self.unary(depth)?;
            if c == b'*' {
                v = self.sized(v * t, at - 1)?;
            } else {
                if crate::OrderedField::is_zero(&t) {
                    return Err(NumberError {
                        at,
                        message: "division by zero".into(),
                    });
                }
                v = self.sized(v / t, at - 1)?;
            }
        }
        Ok(v)
    }

    fn unary(&mut self, depth: usize) -> Result<Quadratic, NumberError> {
        match self.peek() {
            Some(b'-') => {
                self.i += 1;
                Ok(-self.unary(depth + 1)?)
            }
            Some(b'+') => {
                self.i += 1;
                self.unary(depth + 1)
            }
            _ => self.atom(depth),
        }
    }

    fn atom(&mut self, depth: usize) -> Result<Quadratic, NumberError> {
        match self.peek() {
            Some(b'(') => {
                self.i += 1;
                let v = self.expr(depth + 1)?;
                if self.peek() != Some(b')') {
                    return Err(self.err("expected `)`"));
                }
                self.i += 1;
                Ok(v)
            }
            Some(b's') => {
                if !self.s[self.i..].starts_with(b"sqrt") {
                    return Err(self.err(&format!("unexpected `{}`", self.rest_char())));
                }
                self.i += 4;
                if self.peek() != Some(b'(') {
                    return Err(self.err("expected `(` after sqrt"));
                }
                self.i += 1;
                let at = self.i;
                let arg = self.expr(depth + 1)?;
                if self.peek() != Some(b')') {
                    return Err(self.err("expected `)`"));
                }
                self.i += 1;
                self.sqrt(arg, at)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => self.decimal(),
            Some(_) => Err(self.err(&format!("unexpected `{}`", self.rest_char()))),
            None => Err(self.err("number ends too early")),
        }
    }

    fn digits(&mut self) -> &[u8] {
        let start = self.i;
        while self.i < self.s.len() && self.s[self.i].is_ascii_digit() {
            self.i += 1;
        }
        &self.s[start..self.i]
    }

    fn decimal(&mut self) -> Result<Quadratic, NumberError> {
        let start = self.i;
        let int_part = self.digits().to_vec();
        let mut frac = Vec::new();
        if self.s.get(self.i) == Some(&b'.') {
            self.i += 1;
            frac = self.digits().to_vec();
        }
        if int_part.is_empty() && frac.is_empty() {
            self.i = start;
            return Err(self.err("expected digits"));
        }
        let mut exp: i64 = 0;
        if matches!(self.s.get(self.i), Some(b'e' | b'E')) {
            self.i += 1;
            let neg = match self.s.get(self.i) {
                Some(b'-') => {
                    self.i += 1;
                    true
                }
                Some(b'+') => {
                    self.i += 1;
                    false
                }
                _ => false,
            };
            let e = self.digits();
            if e.is_empty() {
                return Err(self.err("expected exponent digits"));
            }
            let e: i64 = std::str::from_utf8(e)
                .ok()
                .and_then(|t| t.parse().ok())
                .unwrap_or(i64::MAX);
            if e > MAX_EXPONENT {
                return Err(NumberError {
                    at: start,
                    message: format!("exponent beyond ±{MAX_EXPONENT}"),
                });
            }
            exp = if neg { -e } else { e };
        }
        let mut all = int_part;
        all.extend_from_slice(&frac);
        let mantissa = BigInt::parse_bytes(&all, 10).unwrap_or_else(BigInt::zero);
        let scale = exp - frac.len() as i64;
        let ten = BigInt::from(10u32);
        let r = if scale >= 0 {
            BigRational::from_integer(mantissa * Pow::pow(&ten, scale as u64))
        } else {
            BigRational::new(mantissa, Pow::pow(&ten, (-scale) as u64))
        };
        self.sized(Quadratic::from_rational(r), start)
    }

    fn sqrt(&mut self, arg: Quadratic, at: usize) -> Result<Quadratic, NumberError> {
        let e = |m: String| NumberError { at, message: m };
        let r = arg
            .as_rational()
            .cloned()
            .ok_or_else(|| e("sqrt takes a rational argument".into()))?;
        if Signed::is_negative(&r) {
            return Err(e("square root of a negative number".into()));
        }
        if Zero::is_zero(&r) {
            return Ok(Quadratic::from_rational(<BigRational as Zero>::zero()));
        }
        // √(p/q) = √(pq)/q
        let n = r.numer() * r.denom();
        let n = n
            .to_u64()
            .filter(|&n| n <= MAX_RADICAND)
            .ok_or_else(|| e(format!("radicand {} is beyond the limit {MAX_RADICAND}", n)))?;
        let (s, d) = square_free_split(n);
        let coef = BigRational::new(BigInt::from(s), r.denom().clone());
        if d == 1 {
            return Ok(Quadratic::from_rational(coef));
        }
        match self.radicand {
            Some(prev) if prev != d => {
                return Err(e(format!(
                    "mixed square-root radicands sqrt({prev}) and sqrt({d}): one file must use one"
                )))
            }
            _ => self.radicand = Some(d),
        }
        Ok(Quadratic::new(<BigRational as Zero>::zero(), coef, d))
    }
}

/// n = s²·d with d square-free, for n ≤ [`MAX_RADICAND`] = 10¹².
///
/// Trial division by p up to ∛(10¹²) = 10⁴ only (≤ 5000 steps, not the 10⁶ of √n: a file
/// may hold thousands of square roots of one large prime). What is left, m, has no prime
/// factor ≤ 10⁴, so at most two (three would exceed 10¹²): m = 1, q, q² or q·q' with q ≠ q'
/// — a square exactly when it is q², which an integer square root tells.
pub(crate) fn square_free_split(mut n: u64) -> (u64, u64) {
    debug_assert!(n <= MAX_RADICAND);
    let (mut s, mut d) = (1u64, 1u64);
    let mut p = 2u64;
    while p <= 10_000 && p * p <= n {
        let mut e = 0;
        while n.is_multiple_of(p) {
            n /= p;
            e += 1;
        }
        s *= p.pow(e / 2);
        if e % 2 == 1 {
            d *= p;
        }
        p += if p == 2 { 1 } else { 2 };
    }
    let r = isqrt(n);
    if r > 1 && r * r == n {
        s *= r;
    } else {
        d *= n;
    }
    (s, d)
}

/// ⌊√n⌋ for n ≤ 10¹², by Newton's method on integers (no floating point, even as a first
/// guess): from x₀ = n the iterates x ← ⌊(x + ⌊n/x⌋)/2⌋ decrease strictly while x > ⌊√n⌋
/// and stop at it; about log₂ n + 6 steps.
fn isqrt(n: u64) -> u64 {
    if n < 2 {
        return n;
    }
    let mut x = n;
    let mut y = x / 2 + n / x / 2 + (x % 2 + (n / x) % 2) / 2;
    while y < x {
        x = y;
        y = (x + n / x) / 2;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::OrderedField;

    fn q(t: &str) -> String {
        parse_number(t).unwrap().value.to_string()
    }

    #[test]
    fn grammar_examples_of_spec() {
        assert_eq!(q("0.1"), "1/10");
        assert_eq!(q("-3"), "-3");
        assert_eq!(q("6/4"), "3/2");
        assert_eq!(q("1e-3"), "1/1000");
        assert_eq!(q("2.5E2"), "250");
        assert_eq!(q("sqrt(3)/2"), "1/2*sqrt(3)");
        assert_eq!(q("-1/2+1/3*sqrt(3)"), "-1/2+1/3*sqrt(3)");
        assert_eq!(q("sqrt(12)"), "2*sqrt(3)");
        assert_eq!(q("sqrt(4)"), "2");
        assert_eq!(q("sqrt(1/2)"), "1/2*sqrt(2)");
        assert_eq!(q("sqrt(3)*sqrt(3)"), "3");
        assert_eq!(q("1/(1+sqrt(2))"), "-1+sqrt(2)");
        assert_eq!(q(" 1 / 3 "), "1/3");
        assert_eq!(q(".5"), "1/2");
    }

    #[test]
    fn errors_say_what() {
        let e = |t: &str| parse_number(t).unwrap_err().message;
        assert_eq!(e(""), "empty number");
        assert_eq!(e("1/0"), "division by zero");
        assert_eq!(e("abc"), "unexpected `a`");
        assert_eq!(e("1.2.3"), "unexpected `.`");
        assert_eq!(e("sqrt(-2)"), "square root of a negative number");
        assert!(e("sqrt(2)+sqrt(3)").starts_with("mixed square-root radicands sqrt(2) and sqrt(3)"));
        assert!(e("1e999").starts_with("exponent beyond"));
        assert!(e(&"9".repeat(300)).contains("limit is 200"));
        assert_eq!(e("sqrt(sqrt(2))"), "sqrt takes a rational argument");
        assert_eq!(e("(1"), "expected `)`");
        assert_eq!(e("inf"), "unexpected `i`");
        assert_eq!(e("NaN"), "unexpected `N`");
        assert_eq!(e("1\n2"), "unexpected `\\n`");
    }

    #[test]
    fn square_free_split_is_correct_by_brute_force() {
        for n in 1..2000u64 {
            let (s, d) = square_free_split(n);
            assert_eq!(s * s * d, n);
            for p in 2..=d {
                assert!(d % (p * p) != 0, "{n}: d={d} not square-free");
            }
        }
    }

    /// The old √n trial division, as the reference for large n.
    fn split_by_full_trial_division(mut n: u64) -> (u64, u64) {
        let (mut s, mut d, mut p) = (1u64, 1u64, 2u64);
        while p * p <= n {
            let mut e = 0;
            while n.is_multiple_of(p) {
                n /= p;
                e += 1;
            }
            s *= p.pow(e / 2);
            d *= p.pow(e % 2);
            p += 1;
        }
        (s, d * n)
    }

    #[test]
    fn square_free_split_of_large_radicands() {
        // primes and products of primes above the trial bound 10⁴, squares of them, and a
        // deterministic spread of n up to the limit
        let (q, q2) = (10_007u64, 10_009u64);
        let mut ns = vec![
            999_999_999_989, // the largest prime ≤ 10¹²
            q * q,
            q * q2,
            q * q * 9_973,
            q * q2 * 9_973,
            4 * q * q,
            MAX_RADICAND,
            999_966_000_289, // 999 983², a prime squared
            1 << 39,
        ];
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..300 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            ns.push(x % MAX_RADICAND + 1);
        }
        for n in ns {
            assert_eq!(
                square_free_split(n),
                split_by_full_trial_division(n),
                "n = {n}"
            );
        }
    }

    #[test]
    fn square_roots_of_a_large_prime_are_cheap() {
        // A file may hold thousands of them; each must not cost 10⁶ divisions.
        // (Speed belongs to benchmarks; this checks the answer on the largest prime allowed.)
        for _ in 0..20_000 {
            let p = parse_number("sqrt(999999999989)").unwrap();
            assert_eq!(p.radicand, Some(999_999_999_989));
        }
    }

    #[test]
    fn isqrt_is_the_integer_square_root() {
        // against the definition r² ≤ n < (r + 1)², on small n, squares and their
        // neighbours, and the limit 10¹²
        let mut ns: Vec<u64> = (0..10_000).collect();
        for r in [3u64, 1000, 999_999, 1_000_000] {
            ns.extend([r * r - 1, r * r, r * r + 1]);
        }
        ns.push(1_000_000_000_000);
        for n in ns {
            let r = isqrt(n);
            assert!(r * r <= n && n < (r + 1) * (r + 1), "isqrt({n}) = {r}");
        }
    }

    #[test]
    fn values_beyond_the_bit_limit_are_refused_at_the_step_that_grows_them() {
        // every single literal the other limits allow fits
        let longest = format!("1.{}e-400", "7".repeat(190));
        assert!(parse_number(&longest).is_ok());
        assert!(parse_number("1e400*1e400*1e400").is_ok());
        let e = parse_number("1e400*1e400*1e400*1e400").unwrap_err();
        assert_eq!(
            e.message,
            "the exact value needs 5318 bits; the limit is 4096 (about 1228 decimal digits)"
        );
        assert_eq!(e.at, 17, "the fourth `*`");
        let e = parse_number("1/1e400/1e400/1e400/1e400").unwrap_err();
        assert!(e.message.starts_with("the exact value needs"), "{e}");
        let e = parse_number("1e400*1e400+1e-400*1e-400").unwrap_err();
        assert!(e.message.starts_with("the exact value needs"), "{e}");
    }

    #[test]
    fn printed_values_read_back_beyond_the_input_limits() {
        let long = format!("-1/{}", "3".repeat(600));
        assert!(parse_number(&long)
            .unwrap_err()
            .message
            .contains("limit is 200"));
        let v = parse_value(&long).unwrap().value;
        assert_eq!(v.to_string(), long);
        let big = format!("{}*sqrt(2)", "9".repeat(2000));
        assert_eq!(parse_value(&big).unwrap().value.to_string(), big);
        assert!(parse_value(&"1".repeat(MAX_VALUE_CHARS + 1))
            .unwrap_err()
            .message
            .contains("limit is 100000"));
        // the grammar is the same
        assert_eq!(parse_value("1/0").unwrap_err().message, "division by zero");
    }

    #[test]
    fn radicand_reported_even_when_cancelled() {
        let p = parse_number("sqrt(2)-sqrt(2)").unwrap();
        assert!(p.value.is_zero());
        assert_eq!(p.radicand, Some(2));
    }
}
