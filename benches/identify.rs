//! The cost of identifying a free decay: the damped-sine fit alone, and the
//! whole identification (noise, release, turning points, fit, span, peaks),
//! on synthetic records of 10⁴ and 10⁵ samples. Run with
//! `cargo bench --bench identify`; the figures are in docs/performance.md.

#[path = "../tests/identify_records/mod.rs"]
mod identify_records;

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use identify_records::Decay;
use zeta::identify::fit::{self, FreeDecay};
use zeta::identify::{Options, Record, identify};

/// ζ = 0.01 at 5 Hz, 40 dB, held for 1 s, then 18 s of decay (about 90
/// periods, until it sinks into the noise): `samples` samples in all.
fn record(samples: f64) -> Record {
    let (held, after) = (1.0, 18.0);
    let decay = Decay {
        zeta: 0.01,
        held,
        after,
        samples_per_period: samples / ((held + after) * Decay::PLAIN.hz),
        ..Decay::PLAIN
    };
    let (time, signal) = decay.record();
    Record {
        time,
        signal,
        signal_name: None,
    }
}

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("identify");
    group.measurement_time(Duration::from_secs(5));
    group.sample_size(20);
    for samples in [1e4, 1e5] {
        let record = record(samples);
        let found = identify(&record, &Options::default()).expect("the record is identified");
        let span = found.span.start..found.span.end;
        // A start σ 10 % and ωd 1 % off (q = ωd² 2 %), a, b, x̄ solved.
        let model = found.fit.model;
        let (time, signal) = (&record.time[span.clone()], &record.signal[span]);
        let start = FreeDecay::linear_start(
            time,
            signal,
            model.t0,
            model.decay_rate * 1.1,
            model.q * 0.98,
        );
        group.throughput(Throughput::Elements(time.len() as u64));
        group.bench_with_input(
            BenchmarkId::new("fit", samples as u64),
            &start,
            |b, start| {
                b.iter(|| fit::fit(black_box(time), black_box(signal), *start).expect("it fits"))
            },
        );
        group.throughput(Throughput::Elements(record.time.len() as u64));
        group.bench_with_input(
            BenchmarkId::new("whole", samples as u64),
            &record,
            |b, record| {
                b.iter(|| identify(black_box(record), &Options::default()).expect("identified"))
            },
        );
    }
    group.finish();
}

criterion_group!(identify_benches, benches);
criterion_main!(identify_benches);
