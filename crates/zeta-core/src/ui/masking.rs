//! The mask of one frame: the model's [`Mask`], worked out once per change
//! of the model (see [`Model::view`]) and applied by every panel to the text it draws, noting which open
//! exercises it hid something for, so that the lesson pane can say which
//! other step (or lesson) holds the answer and the footer can say once
//! what a `?` is.

use std::cell::RefCell;
use std::collections::BTreeSet;

use crate::app::Model;
use crate::app::mask::{Mask, Place};

/// What the frame hides, and what it hid so far.
#[derive(Debug)]
pub struct FrameMask<'a> {
    mask: &'a Mask,
    /// The sources (see [`Mask::places`]) something was hidden for.
    hits: RefCell<BTreeSet<usize>>,
}

impl<'a> FrameMask<'a> {
    /// The mask of `model`'s frame.
    pub fn new(model: &'a Model) -> FrameMask<'a> {
        FrameMask {
            mask: model.mask(),
            hits: RefCell::default(),
        }
    }

    /// `text` with every number that shows a hidden value as `?`.
    pub fn text(&self, text: &str) -> String {
        let mut hits = self.hits.borrow_mut();
        self.mask.giveaway.mask_noting(text, &mut |source| {
            hits.insert(source);
        })
    }

    /// Whether the step's formula `index` states an open formula answer
    /// (then it is drawn hidden, and that is noted).
    pub fn hides_formula(&self, index: usize) -> bool {
        let source = self.mask.hides_formula(index);
        if let Some(source) = source {
            self.hits.borrow_mut().insert(source);
        }
        source.is_some()
    }

    /// Whether the readouts leave out the goal `name` (noted when it is).
    pub fn hides_goal(&self, name: &str) -> bool {
        let source = self.mask.hides_goal(name);
        if let Some(source) = source {
            self.hits.borrow_mut().insert(source);
        }
        source.is_some()
    }

    /// Whether anything of the frame was hidden so far.
    pub fn hid_anything(&self) -> bool {
        !self.hits.borrow().is_empty()
    }

    /// The first exercise, other than the one at `here`, that something
    /// was hidden for so far.
    pub fn hidden_for_elsewhere(&self, here: Place) -> Option<Place> {
        let hits = self.hits.borrow();
        hits.iter()
            .map(|&source| self.mask.places[source])
            .find(|&place| place != here)
    }
}
