//! Sampling throughput of the three methods, and the cost of the CLI's CSV
//! output. Run with `cargo bench --bench sampling` (about a minute and a
//! half on 2 cores); the figures are recorded in docs/performance.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use zeta::cli::output::Format;
use zeta::cli::response::{self, MethodArg, MotionArgs, ResponseArgs};
use zeta::physics::{Figures, Method, Params, Response, Sampler};

/// Samples per sampling run.
const SAMPLES: usize = 10_000;

/// Rows per CSV run.
const CSV_ROWS: usize = 100_000;

/// The benchmarked systems: the reference curve (ζ = 0.125), an overdamped
/// one (ζ = 2) and a stiff one (ζ = 100, roots −0.1 and −4000 1/s).
fn cases() -> [(&'static str, Params); 3] {
    let with_c = |c| Params {
        c,
        ..Params::REFERENCE
    };
    [
        ("reference", Params::REFERENCE),
        ("overdamped", with_c(8.0)),
        ("stiff", with_c(400.0)),
    ]
}

/// x summed over every sample, so that no sample can be optimized away.
fn sample_sum(sampler: &Sampler, method: Method, t_end: f64) -> f64 {
    sampler
        .samples(method, t_end, SAMPLES)
        .expect("valid request")
        .map(|sample| sample.expect("sampling succeeds").1.x)
        .sum()
}

/// N = 10⁴ samples over each case's natural span, by each method.
fn sampling(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("sampling");
    group.throughput(Throughput::Elements(SAMPLES as u64));
    for (name, params) in cases() {
        let sampler = Sampler::new(&params);
        let t_end = Figures::new(&Response::new(&params)).natural_span;
        for method in Method::ALL {
            group.bench_with_input(
                BenchmarkId::new(method.name(), name),
                &method,
                |bencher, &method| bencher.iter(|| black_box(sample_sum(&sampler, method, t_end))),
            );
        }
    }
    group.finish();
}

/// `zeta response --t-end 10 --samples 100000 --format csv` in process, into
/// a sink: sampling (exact) plus formatting, without the pipe.
fn csv_output(criterion: &mut Criterion) {
    let args = ResponseArgs {
        motion: MotionArgs {
            t_end: Some("10".to_string()),
            ..MotionArgs::default()
        },
        samples: CSV_ROWS,
        method: MethodArg::Exact,
        format: Format::Csv,
    };
    let mut group = criterion.benchmark_group("cli");
    group.throughput(Throughput::Elements(CSV_ROWS as u64));
    group.bench_function("response_csv", |bencher| {
        bencher.iter(|| response::run(black_box(&args), &mut std::io::sink()).expect("runs"))
    });
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(20)
}

criterion_group! {
    name = benches;
    config = config();
    targets = sampling, csv_output
}
criterion_main!(benches);
