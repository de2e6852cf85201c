//! The `crt` fuzz checker (`tests/fuzz/checks/crt.rs`: arbitrary `Crt` parameters and times through `CrtFrame::warp` and `render_cpu`) on
//! stable: over the committed corpus `fuzz/corpus/crt/`, fixed-seed random
//! bytes, and a proptest budget.

checker_tests!(crt, seed: 0x5eed_0023, random: (300, 300), proptest: (48, 300));
