//! The `terrain` fuzz checker (`tests/fuzz_checks/terrain.rs`) on stable: over
//! the committed corpus `fuzz/corpus/terrain/`, fixed-seed random bytes, and a
//! proptest budget.

#[path = "fuzz_checks/common.rs"]
mod common;
#[path = "fuzz_checks/terrain.rs"]
mod terrain;

use proptest::prelude::*;

#[test]
fn corpus() {
    assert!(common::run_corpus("terrain", terrain::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz_terrain replay` reruns one input.
    common::replay_env(terrain::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0015, 1500, 600, terrain::check);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..600)) {
        terrain::check(&data);
    }
}
