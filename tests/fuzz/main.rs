//! The fuzz checkers on stable: each over its committed corpus
//! (`fuzz/corpus/<target>/`), fixed-seed random bytes and a proptest budget;
//! and regression tests for what the fuzz targets found.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

mod checks;

/// The tests every checker gets, written once: its committed corpus
/// (`fuzz/corpus/<target>/`, which must not be empty), `replay` of the one
/// input named by `DIEGETIC_FUZZ_INPUT`
/// (`DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz <target>::replay`),
/// `count` fixed-seed random inputs of up to `len` bytes, and optionally a
/// proptest budget of `cases` inputs up to `len` bytes, whose past failures
/// are kept beside the invoking file (`<target>.proptest-regressions`; by
/// default proptest would keep them in tests/proptest-regressions/).
macro_rules! checker_tests {
    ($target:ident, seed: $seed:expr, random: ($count:expr, $len:expr)
     $(, proptest: ($cases:expr, $plen:expr))? $(,)?) => {
        #[test]
        fn corpus() {
            assert!(
                crate::checks::common::run_corpus(stringify!($target), crate::checks::$target::check) > 0
            );
        }

        #[test]
        fn replay() {
            crate::checks::common::replay_env(crate::checks::$target::check);
        }

        #[test]
        fn random_inputs() {
            crate::checks::common::run_random($seed, $count, $len, crate::checks::$target::check);
        }

        $(
            proptest::proptest! {
                #![proptest_config(proptest::prelude::ProptestConfig {
                    cases: $cases,
                    failure_persistence: Some(Box::new(
                        proptest::test_runner::FileFailurePersistence::WithSource("proptest-regressions"),
                    )),
                    ..proptest::prelude::ProptestConfig::default()
                })]
                #[test]
                fn proptest_bytes(data in proptest::collection::vec(proptest::prelude::any::<u8>(), 0..$plen)) {
                    crate::checks::$target::check(&data);
                }
            }
        )?
    };
}

mod big_tree;
mod canvas;
mod crt;
mod damage;
mod events;
mod font;
mod hit_test;
mod image;
mod raycast;
mod regressions;
mod spline;
mod terrain;
mod text;
