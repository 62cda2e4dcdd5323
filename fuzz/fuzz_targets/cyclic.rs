//! Cyclic `.cell` files: parse, lower (`robot NAME: cyclic`) and format any input; on a cell
//! that lowers and has at most 120 activities, a 2-s solve whose schedule must be finite, not
//! negative and accepted by the checker. A rejection always has a positioned diagnostic
//! (`tests/common/replay.rs::cyclic_front`, `cyclic_pipeline`). Seeds: `fuzz/corpus-seeds/cyclic`.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/common/replay.rs"]
mod replay;

fuzz_target!(|data: &[u8]| {
    let (text, _) = cellc::decode(data);
    match replay::cyclic_front("fuzz.cell", &text) {
        Ok(Some(cell)) => {
            if let Err(e) = replay::cyclic_pipeline(&cell) {
                panic!("{e}");
            }
        }
        Ok(None) => {}
        Err(e) => panic!("{e}"),
    }
});
