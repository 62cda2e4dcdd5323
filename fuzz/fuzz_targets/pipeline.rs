//! On inputs that lower: a bounded `energy` (the DP on a small grid) and `solve` (a 2 s
//! budget), cells of at most 24 operations. No panic, and every number of the results
//! finite (`tests/common/replay.rs::pipeline`).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/common/replay.rs"]
mod replay;

fuzz_target!(|data: &[u8]| {
    let (text, _) = cellc::decode(data);
    match replay::front("fuzz.cell", &text) {
        Ok(replay::Front::Cell(cell)) => {
            if let Err(e) = replay::pipeline(&cell) {
                panic!("{e}");
            }
        }
        Ok(replay::Front::Rejected) => {}
        Err(e) => panic!("{e}"),
    }
});
