//! Independent computations of a sweep (one per parameter value) spread over the machine's
//! cores, results in the order of the inputs, so that a parallel sweep gives the same numbers
//! as a serial one. In wasm (no threads) everything runs on the calling thread.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex, PoisonError, mpsc};

/// Threads a sweep may use: the machine's cores natively, one in wasm.
pub fn worker_threads() -> usize {
    if cfg!(target_arch = "wasm32") {
        1
    } else {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    }
}

/// `f` applied to every item on up to `threads` threads (each takes the next item not yet
/// taken), the results in the order of `items`. One thread, or one item, runs on the caller's.
/// A panic in `f` is resumed on the caller's thread.
pub fn map_ordered<T, R, F>(items: &[T], threads: usize, f: F) -> Vec<R>
where
    T: Sync,
    R: Send,
    F: Fn(&T) -> R + Sync,
{
    let mut out = Vec::with_capacity(items.len());
    // Every result is kept, so the window is the whole list.
    let done: Result<(), std::convert::Infallible> =
        for_each_ordered(items, threads, items.len(), f, |_, r| {
            out.push(r);
            Ok(())
        });
    match done {
        Ok(()) => out,
    }
}

/// How far the consumer of [`for_each_ordered`] has come and whether the workers are to stop,
/// with the condition variable the waiting workers sleep on.
struct Gate {
    state: Mutex<GateState>,
    wake: Condvar,
}

struct GateState {
    consumed: usize,
    stop: bool,
}

impl Gate {
    fn state(&self) -> std::sync::MutexGuard<'_, GateState> {
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Waits until item `k` is fewer than `window` ahead of the consumer; false if the workers
    /// are to stop instead.
    fn room_for(&self, k: usize, window: usize) -> bool {
        let mut g = self.state();
        while !g.stop && k >= g.consumed + window {
            g = self.wake.wait(g).unwrap_or_else(PoisonError::into_inner);
        }
        !g.stop
    }

    /// The consumer has taken `count` items.
    fn consumed(&self, count: usize) {
        self.state().consumed = count;
        self.wake.notify_all();
    }

    /// Stops every worker at its next item (one waiting for room included).
    fn stop(&self) {
        self.state().stop = true;
        self.wake.notify_all();
    }
}

/// Stops the other workers when a worker unwinds from a panic in `f`, so that none waits for
/// room the consumer will never make (the consumer then sees every sender gone).
struct StopOnPanic<'a>(&'a Gate);

impl Drop for StopOnPanic<'_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.stop();
        }
    }
}

/// `f` applied to every item on up to `threads` worker threads, and `consume(k, result)` called
/// on the caller's thread for k = 0, 1, … in the order of `items` as the results come in, so that
/// the consumer runs beside the workers rather than after them. At most `window` results (at
/// least one per thread) are computed ahead of the next one to consume, a bound on the memory
/// held. An error from `consume` stops the workers (each finishes the item it is on) and is
/// returned. One thread, or one item, runs everything on the caller's thread. A panic in `f` is
/// resumed on the caller's thread.
pub fn for_each_ordered<T, R, E, F, C>(
    items: &[T],
    threads: usize,
    window: usize,
    f: F,
    mut consume: C,
) -> Result<(), E>
where
    T: Sync,
    R: Send,
    F: Fn(&T) -> R + Sync,
    C: FnMut(usize, R) -> Result<(), E>,
{
    let threads = threads.min(items.len());
    if threads <= 1 {
        for (k, item) in items.iter().enumerate() {
            consume(k, f(item))?;
        }
        return Ok(());
    }
    let window = window.max(threads);
    let next = AtomicUsize::new(0);
    let gate = Gate {
        state: Mutex::new(GateState {
            consumed: 0,
            stop: false,
        }),
        wake: Condvar::new(),
    };
    let (tx, rx) = mpsc::channel::<(usize, R)>();
    std::thread::scope(|scope| {
        let (next, gate, f) = (&next, &gate, &f);
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                let tx = tx.clone();
                scope.spawn(move || {
                    let _guard = StopOnPanic(gate);
                    loop {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        let Some(item) = items.get(k) else {
                            return;
                        };
                        if !gate.room_for(k, window) || tx.send((k, f(item))).is_err() {
                            return;
                        }
                    }
                })
            })
            .collect();
        drop(tx);
        let mut consume_all = || -> Result<(), E> {
            let mut arrived: BTreeMap<usize, R> = BTreeMap::new();
            for k in 0..items.len() {
                let r = loop {
                    if let Some(r) = arrived.remove(&k) {
                        break r;
                    }
                    match rx.recv() {
                        Ok((j, r)) => {
                            arrived.insert(j, r);
                        }
                        // Every worker has ended without item k: one panicked (resumed below).
                        Err(_) => return Ok(()),
                    }
                };
                consume(k, r)?;
                gate.consumed(k + 1);
            }
            Ok(())
        };
        let result = consume_all();
        // Whatever ended the loop, the workers waiting for room stop.
        gate.stop();
        for w in workers {
            if let Err(panic) = w.join() {
                std::panic::resume_unwind(panic);
            }
        }
        result
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The results come back in the order of the items, whatever the thread count.
    #[test]
    fn keeps_the_order_of_the_items() {
        let items: Vec<u64> = (0..1000).collect();
        let serial: Vec<u64> = items.iter().map(|k| k * k + 1).collect();
        for threads in [1, 2, 3, 8] {
            assert_eq!(map_ordered(&items, threads, |k| k * k + 1), serial);
        }
        assert!(map_ordered(&[] as &[u64], 4, |k| *k).is_empty());
    }

    /// A panic in one item reaches the caller.
    #[test]
    fn a_panic_reaches_the_caller() {
        let items: Vec<u32> = (0..50).collect();
        let r = std::panic::catch_unwind(|| {
            map_ordered(&items, 2, |&k| {
                assert!(k != 17, "item 17");
                k
            })
        });
        assert!(r.is_err());
    }

    /// The consumer sees every result once, in order, whatever the thread count and window;
    /// an error stops the sweep there; a panic in `f` reaches the caller.
    #[test]
    fn consumes_in_order_and_stops_at_an_error() {
        let items: Vec<u64> = (0..500).collect();
        for (threads, window) in [(1, 4), (2, 1), (2, 8), (3, 64), (8, 2)] {
            let mut seen = Vec::new();
            let r: Result<(), ()> = for_each_ordered(
                &items,
                threads,
                window,
                |k| k * k + 1,
                |k, r| {
                    seen.push((k, r));
                    Ok(())
                },
            );
            assert_eq!(r, Ok(()));
            let want: Vec<(usize, u64)> = items.iter().map(|&k| (k as usize, k * k + 1)).collect();
            assert_eq!(seen, want, "{threads} threads, window {window}");
            let mut count = 0;
            let r = for_each_ordered(
                &items,
                threads,
                window,
                |k| *k,
                |k, _| {
                    count += 1;
                    if k == 123 { Err(k) } else { Ok(()) }
                },
            );
            assert_eq!((r, count), (Err(123), 124));
        }
        let r = std::panic::catch_unwind(|| {
            for_each_ordered(
                &items,
                2,
                4,
                |&k| {
                    assert!(k != 17, "item 17");
                    k
                },
                |_, _| Ok::<(), ()>(()),
            )
        });
        assert!(r.is_err());
    }
}
