//! A minimal executor for wgpu's futures, which resolve without a reactor on
//! native backends (wgpu drives them from `request_*` / `Device::poll`).

use std::future::Future;
use std::pin::pin;
use std::task::{Context, Poll, Waker};

/// Polls `fut` to completion on this thread (wgpu futures on native
/// backends: error scopes, adapter and device requests).
pub fn block_on<F: Future>(fut: F) -> F::Output {
    let mut fut = pin!(fut);
    let mut cx = Context::from_waker(Waker::noop());
    loop {
        if let Poll::Ready(v) = fut.as_mut().poll(&mut cx) {
            return v;
        }
        std::thread::yield_now();
    }
}
