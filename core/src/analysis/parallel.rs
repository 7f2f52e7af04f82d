//! Independent computations of a sweep (one per parameter value) spread over the machine's
//! cores, results in the order of the inputs, so that a parallel sweep gives the same numbers
//! as a serial one. In wasm (no threads) everything runs on the calling thread.

use std::sync::atomic::{AtomicUsize, Ordering};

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
    let threads = threads.min(items.len());
    if threads <= 1 {
        return items.iter().map(f).collect();
    }
    let next = AtomicUsize::new(0);
    let mut done: Vec<(usize, R)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        let Some(item) = items.get(k) else {
                            return mine;
                        };
                        mine.push((k, f(item)));
                    }
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| match w.join() {
                Ok(mine) => mine,
                Err(panic) => std::panic::resume_unwind(panic),
            })
            .collect()
    });
    done.sort_by_key(|(k, _)| *k);
    done.into_iter().map(|(_, r)| r).collect()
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
}
