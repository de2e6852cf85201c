//! The `crt` fuzz checker (`tests/fuzz/checks/crt.rs`: arbitrary `Crt` parameters and times through `CrtFrame::warp` and `render_cpu`) on
//! stable: over the committed corpus `fuzz/corpus/crt/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, crt};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("crt", crt::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz crt::replay` reruns one input.
    common::replay_env(crt::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0023, 300, 300, crt::check);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 48,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..300)) {
        crt::check(&data);
    }
}
