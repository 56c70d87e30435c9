//! Everything the physics layer says about one system, computed once.

use super::{ClosedForm, Derived, Figures, ParamError, Params, Response};

/// The parameters with their response, derived quantities, closed form and figures.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    pub params: Params,
    pub response: Response,
    pub derived: Derived,
    pub closed_form: ClosedForm,
    pub figures: Figures,
}

impl Analysis {
    /// The analysis of `params`, once they pass [`Params::validate`].
    pub fn new(params: &Params) -> Result<Analysis, ParamError> {
        params.validate()?;
        let response = Response::new(params);
        Ok(Analysis {
            params: *params,
            derived: Derived::from_response(&response),
            closed_form: ClosedForm::new(params),
            figures: Figures::new(&response),
            response,
        })
    }
}
