//! Sample i's random stream depends on (seed, i) only: ChaCha12 keyed by the seed, with its
//! stream number set to i. Keys draw in the byte-wise order of their names; each redraw takes
//! the next values of the same stream.

use super::spec::{MAX_REDRAWS, Spec};
use crate::model::Inputs;
use crate::preset::fields;
use rand::SeedableRng;
use rand_chacha::ChaCha12Rng;

/// The generator of sample `index` of a run seeded `seed`.
pub fn stream(seed: u64, index: u64) -> ChaCha12Rng {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    let mut rng = ChaCha12Rng::from_seed(key);
    rng.set_stream(index);
    rng
}

/// The values drawn for one sample, in key order; `Err` names the key still refused after
/// every redraw (the values drawn before it are kept).
pub fn draw(spec: &Spec, seed: u64, index: u64) -> (Vec<Option<f64>>, Result<(), String>) {
    let mut rng = stream(seed, index);
    let mut values = vec![None; spec.keys.len()];
    for (slot, d) in values.iter_mut().zip(&spec.keys) {
        let kept = (0..=MAX_REDRAWS)
            .map(|_| d.dist.draw(&mut rng))
            .find(|&v| d.dist.accepts(v, d.rule));
        match kept {
            Some(v) => *slot = Some(v),
            None => {
                return (
                    values,
                    Err(format!(
                        "{}: every draw of {} redraws fell outside its min/max or its rule",
                        d.key, MAX_REDRAWS
                    )),
                );
            }
        }
    }
    (values, Ok(()))
}

/// `base` with the drawn values set, checked like `--set`.
pub fn apply(spec: &Spec, base: &Inputs, values: &[Option<f64>]) -> Result<Inputs, String> {
    let mut inputs = base.clone();
    for (d, v) in spec.keys.iter().zip(values) {
        if let Some(v) = v {
            fields::set_number(&mut inputs, &d.key, *v).map_err(|e| e.to_string())?;
        }
    }
    Ok(inputs)
}
