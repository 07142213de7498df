//! Which runs are on screen: the current settings alone, both roots of α‴, or every model.

use tumble_core::model::{Inputs, ModelKind, Root};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Overlay {
    #[default]
    Single,
    Roots,
    Models,
}

/// One run's settings that the overlays vary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Variant {
    pub model: ModelKind,
    pub root: Root,
}

impl Overlay {
    /// `b` and `c` each toggle their own overlay and replace the other.
    pub fn toggled(self, other: Overlay) -> Overlay {
        if self == other {
            Overlay::Single
        } else {
            other
        }
    }

    pub fn variants(self, inputs: &Inputs) -> Vec<Variant> {
        let (model, root) = (inputs.run.model, inputs.run.root);
        match self {
            Overlay::Single => vec![Variant { model, root }],
            Overlay::Roots => [Root::Plus, Root::Minus]
                .map(|root| Variant { model, root })
                .to_vec(),
            Overlay::Models => ModelKind::ALL.map(|model| Variant { model, root }).to_vec(),
        }
    }

    /// Each variant's inputs: the current ones with the overlay's setting changed. A model
    /// with no place for wind or pitch damping runs without them, as it would be refused
    /// with them, so that `c` still compares the models.
    pub fn runs(self, inputs: &Inputs) -> Vec<(Variant, Inputs)> {
        self.variants(inputs)
            .into_iter()
            .map(|v| {
                let mut i = inputs.clone();
                i.run.model = v.model;
                i.run.root = v.root;
                if v.model != inputs.run.model {
                    if !v.model.has_wind() {
                        i.wind = Default::default();
                    }
                    if !v.model.has_damping() {
                        i.rocket.pitch_damping = 0.0;
                    }
                }
                (v, i)
            })
            .collect()
    }

    /// How the legend and the summary name a variant; the minus root carries the source's `*`.
    pub fn label(self, v: Variant) -> String {
        let root = match v.root {
            Root::Plus => "plus",
            Root::Minus => "minus *",
        };
        let model = v.model.name();
        match self {
            Overlay::Single => format!("{model}, {root}"),
            Overlay::Roots => root.into(),
            Overlay::Models => model.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn models_without_wind_or_damping_run_without_them_in_the_overlay() {
        let mut inputs = Inputs::default();
        inputs.run.model = ModelKind::Planar;
        inputs.wind.speed_m_s = 10.0;
        inputs.rocket.pitch_damping = -3.0;
        let runs = Overlay::Models.runs(&inputs);
        for (v, i) in &runs {
            assert!(tumble_core::preset::validate(i).is_ok(), "{:?}", v.model);
            assert_eq!(i.wind.speed_m_s != 0.0, v.model.has_wind(), "{:?}", v.model);
            assert_eq!(
                i.rocket.pitch_damping != 0.0,
                v.model.has_damping(),
                "{:?}",
                v.model
            );
        }
    }
}
