//! railvti: railway vehicle–track interaction with wheel flats.
//!
//! `model` is the physics of `MODEL.md` and knows nothing of FMI; `fmi` is a generic FMI 2.0
//! co-simulation layer; `fmus` holds the thin adapters that expose the model as FMUs.

pub mod fmi;
pub mod fmus;
pub mod model;
