//! Times the basis stream on generated columns: `cargo run --release -p polybound-kernel
//! --example stream_speed -- W K DIGITS` (W = 3 or 6, K contacts, entries with DIGITS
//! decimals). Prints bases per second and the filter's fallbacks.
use num_bigint::BigInt;
use polybound_exact::{OrderedField, Rational};
use polybound_kernel::{Prepared, Stats, Stream};

fn run<const W: usize>(k: usize, digits: u32) {
    let per = if W == 3 { 2 } else { 3 };
    let mut z: u64 = 88172645463325252;
    let mut rnd = |lo: i64, hi: i64| {
        z ^= z << 13;
        z ^= z >> 7;
        z ^= z << 17;
        lo + (z % (hi - lo + 1) as u64) as i64
    };
    let den = BigInt::from(10).pow(digits);
    let scale = 10i64.pow(digits.min(6));
    let cols: Vec<[Rational; W]> = (0..k * per)
        .map(|_| {
            std::array::from_fn(|_| {
                Rational::new(BigInt::from(rnd(-1000 * scale, 1000 * scale)), den.clone())
            })
        })
        .collect();
    let w: [Rational; W] = std::array::from_fn(|_| Rational::from_i64(rnd(-5, 5)));
    let active = vec![true; cols.len()];
    let t = std::time::Instant::now();
    let s = Stream::new(Prepared::<W>::new(&cols, &active, &[w]).unwrap());
    let prep_t = t.elapsed();
    let t = std::time::Instant::now();
    let (count, sum) = s.fold(
        0,
        || (0u64, 0.0f64),
        |a, v| {
            a.0 += 1;
            a.1 += v.y[0].lo;
        },
        |a, b| (a.0 + b.0, a.1 + b.1),
    );
    let el = t.elapsed();
    println!("W={W} k={k} digits={digits} tier={} delta={:e}: {count} bases in {el:?} (prep {prep_t:?}), {:.1} M/s, exact solves {}, checksum {sum:e}",
        s.prep.tier.name(), 0.0, count as f64 / el.as_secs_f64() / 1e6, Stats::get(&s.stats.exact_solves));
}

fn main() {
    let a: Vec<usize> = std::env::args()
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    match a[0] {
        3 => run::<3>(a[1], a[2] as u32),
        _ => run::<6>(a[1], a[2] as u32),
    }
}
