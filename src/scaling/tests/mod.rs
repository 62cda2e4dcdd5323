//! White-box tests of the scaling stage: they build its models from path samples directly, so
//! they live in the crate (the end-to-end tests in `tests/` see only the facade).

mod cost_sums;
mod exact;
mod scaling;
