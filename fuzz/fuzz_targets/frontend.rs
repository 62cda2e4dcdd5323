//! Parse, lower and check (and format) any input: no panic, and a rejection always has a
//! diagnostic with a position. Seeds: `examples/` and `tests/fixtures/` (docs/testing.md).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/common/replay.rs"]
mod replay;

fuzz_target!(|data: &[u8]| {
    let (text, _) = cellc::decode(data);
    if let Err(e) = replay::front("fuzz.cell", &text) {
        panic!("{e}");
    }
});
