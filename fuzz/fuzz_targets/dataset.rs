//! Benchmark datasets (XML, `dataset.xsd`): parse any input; each instance (at most 3) is
//! written as a cyclic `.cell` that must read back as the instance, and the first one, if
//! small, gets a 2-s solve checked as in the `cyclic` target. A rejection always has a
//! positioned diagnostic (`tests/common/replay.rs::dataset_front`). Seeds:
//! `fuzz/corpus-seeds/dataset`.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/common/replay.rs"]
mod replay;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match replay::dataset_front("fuzz.xml", text, 3) {
        Ok(cells) => {
            if let Some(cell) = cells.first()
                && let Err(e) = replay::cyclic_pipeline(cell)
            {
                panic!("{e}");
            }
        }
        Err(e) => panic!("{e}"),
    }
});
