//! Class counts and fractions of a set of classified points.

use std::collections::BTreeMap;

use super::engine::SweepItem;
use crate::classify::{Classification, MotionClass, NonPlanarClassification};

/// A result that carries a motion class.
pub trait Classified {
    /// The class.
    fn class(&self) -> MotionClass;
}

impl Classified for Classification {
    fn class(&self) -> MotionClass {
        self.class
    }
}

impl Classified for NonPlanarClassification {
    fn class(&self) -> MotionClass {
        self.class
    }
}

/// How many points fell in each class (and how many failed).
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ClassCounts {
    /// Number of points.
    pub total: usize,
    /// Points per class (classes with no point are absent).
    pub classes: BTreeMap<MotionClass, usize>,
    /// Points whose classification failed.
    pub failed: usize,
}

/// The counts of [`ClassCounts`] divided by the number of points.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ClassFractions {
    /// Fraction of the points in each class.
    pub classes: BTreeMap<MotionClass, f64>,
    /// Fraction of the points whose classification failed.
    pub failed: f64,
    /// Fraction of the points whose motion is cohesive ([`MotionClass::is_cohesive`]).
    pub cohesive: f64,
}

impl ClassCounts {
    /// Counts classes (`None`: a failed point).
    pub fn from_classes(classes: impl IntoIterator<Item = Option<MotionClass>>) -> Self {
        let mut c = ClassCounts::default();
        for class in classes {
            c.add(class);
        }
        c
    }

    /// Counts the classes of computed points.
    pub fn of<P, R: Classified>(items: &[SweepItem<P, R>]) -> Self {
        Self::from_classes(items.iter().map(|it| it.result.as_ref().ok().map(R::class)))
    }

    /// Adds one point.
    pub fn add(&mut self, class: Option<MotionClass>) {
        self.total += 1;
        match class {
            Some(c) => *self.classes.entry(c).or_insert(0) += 1,
            None => self.failed += 1,
        }
    }

    /// Points in `class`.
    pub fn count(&self, class: MotionClass) -> usize {
        self.classes.get(&class).copied().unwrap_or(0)
    }

    /// Points whose motion is cohesive.
    pub fn cohesive(&self) -> usize {
        self.classes
            .iter()
            .filter(|(c, _)| c.is_cohesive())
            .map(|(_, n)| n)
            .sum()
    }

    /// The fractions (all 0 for no point).
    pub fn fractions(&self) -> ClassFractions {
        let f = |n: usize| {
            if self.total == 0 {
                0.0
            } else {
                n as f64 / self.total as f64
            }
        };
        ClassFractions {
            classes: self.classes.iter().map(|(&c, &n)| (c, f(n))).collect(),
            failed: f(self.failed),
            cohesive: f(self.cohesive()),
        }
    }
}
