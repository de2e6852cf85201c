//! The `terrain` fuzz checker (`tests/fuzz/checks/terrain.rs`) on stable: over
//! the committed corpus `fuzz/corpus/terrain/`, fixed-seed random bytes, and a
//! proptest budget.

use crate::checks::{common, terrain};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("terrain", terrain::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz terrain::replay` reruns one input.
    common::replay_env(terrain::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0015, 1500, 600, terrain::check);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 128,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..600)) {
        terrain::check(&data);
    }
}
