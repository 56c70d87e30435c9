//! `zeta response` streams: the memory it holds does not grow with the
//! number of rows. `cli::response::run` (what the binary's `main` calls)
//! writes 2 × 10⁴ and then 2 × 10⁵ CSV rows (1.8 and 18 MB) into a
//! counting sink, in process, and a counting allocator records the most
//! heap memory live at once during each run: it must stay below 1 MiB and
//! not grow from the smaller run to the larger (a writer that kept its rows
//! would hold the 1.8 MB of the smaller one already).
//!
//! This replaced a test that piped 2 × 10⁶ rows out of the debug binary and
//! read its peak resident set size from /proc (12.6 s of a debug run, Linux
//! only): the allocator sees every byte of the heap on every platform, and
//! the pipe adds nothing that `run` itself does not (it writes through the
//! same 64 KiB buffer into whatever `Write` it is given).

use std::alloc::{GlobalAlloc, Layout, System};
use std::io::{self, Write};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use zeta::cli::output::Format;
use zeta::cli::response::{self, MethodArg, MotionArgs, ResponseArgs};

/// The system allocator, counting the bytes live and the most live at once.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let pointer = unsafe { System.alloc(layout) };
        if !pointer.is_null() {
            let live = LIVE.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(live, Ordering::SeqCst);
        }
        pointer
    }

    unsafe fn dealloc(&self, pointer: *mut u8, layout: Layout) {
        unsafe { System.dealloc(pointer, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::SeqCst);
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The runs measure one at a time (the peak is the whole process's).
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// A `Write` that only counts the bytes and lines given to it.
#[derive(Default)]
struct Counter {
    bytes: u64,
    lines: u64,
}

impl Write for Counter {
    fn write(&mut self, buffer: &[u8]) -> io::Result<usize> {
        self.bytes += buffer.len() as u64;
        self.lines += buffer.iter().filter(|&&byte| byte == b'\n').count() as u64;
        Ok(buffer.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

/// The heap memory held above what was live before, bytes: the most the
/// run held at once, and the output it wrote.
fn run(samples: usize) -> (usize, Counter) {
    let _turn = ONE_AT_A_TIME
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    let args = ResponseArgs {
        motion: MotionArgs {
            t_end: Some("10".to_string()),
            ..MotionArgs::default()
        },
        samples,
        method: MethodArg::Exact,
        format: Format::Csv,
    };
    let mut out = Counter::default();
    let before = LIVE.load(Ordering::SeqCst);
    PEAK.store(before, Ordering::SeqCst);
    response::run(&args, &mut out).expect("zeta response runs");
    (PEAK.load(Ordering::SeqCst) - before, out)
}

/// The most heap memory a run may hold: the 64 KiB write buffer, one line,
/// the parsed arguments and the sampler, with room to spare.
const HELD_BOUND: usize = 1 << 20;

#[test]
fn response_streams_without_growing_memory() {
    let (small, small_out) = run(20_000);
    let (large, large_out) = run(200_000);
    for (held, out, rows) in [(small, &small_out, 20_000), (large, &large_out, 200_000)] {
        assert_eq!(out.lines, rows + 1, "header plus one row a sample");
        assert!(
            out.bytes > HELD_BOUND as u64,
            "the output ({} bytes) must exceed the bound for the test to mean anything",
            out.bytes
        );
        assert!(
            held < HELD_BOUND,
            "{held} bytes held while writing {} bytes of {rows} rows",
            out.bytes
        );
    }
    assert!(
        large <= small + 4096,
        "the memory held grows with the rows: {small} → {large} bytes"
    );
    assert!(large_out.bytes > 8 * small_out.bytes);
}
