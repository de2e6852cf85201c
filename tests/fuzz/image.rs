//! The `image` fuzz checker (`tests/fuzz/checks/image.rs`: image data from arbitrary sizes and bytes, PNG decoding, scaled drawing) on
//! stable: over the committed corpus `fuzz/corpus/image/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, image};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("image", image::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz image::replay` reruns one input.
    common::replay_env(image::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0021, 400, 1200, image::check);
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
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..1200)) {
        image::check(&data);
    }
}
