//! Process-wide settings that make candle's training steps fast on CPU. A program
//! that trains or evaluates networks (the `vclight` binary, the Python package) calls
//! [`tune_for_networks`] first thing, before any thread starts.

/// Keeps freed tensor buffers in the heap instead of returning them to the kernel:
/// candle allocates and frees many buffers of a few hundred KiB per training step, and
/// glibc's defaults turn each into fresh mmaps and page faults (measured: the PPO step
/// takes 71 ms with the defaults, 49 ms with these settings, before other changes).
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn tune_allocator() {
    // SAFETY: mallopt only changes allocator parameters; called before any thread starts.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 64 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 128 << 20);
        libc::mallopt(libc::M_TOP_PAD, 64 << 20);
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn tune_allocator() {}

/// The allocator settings above, and candle's elementwise thread pool off unless
/// `CANDLE_NUM_THREADS` asks for it: candle hands large tensors to a pool of spinning
/// workers (default: all cores), while vclight already keeps every core busy with its
/// own parallelism (actor beside critic, DQN batch halves, environments on worker
/// threads); on 2 cores the spinning workers only steal time from it (measured: PPO
/// step 24–26 ms with the pool, 21.9 ms without).
///
/// # Safety
/// Sets an environment variable: call it before any other thread exists.
pub unsafe fn tune_for_networks() {
    if std::env::var_os("CANDLE_NUM_THREADS").is_none() {
        // SAFETY: the caller guarantees no other thread exists yet.
        unsafe { std::env::set_var("CANDLE_NUM_THREADS", "1") };
    }
    tune_allocator();
}
