//! Small checks every validation pass shares.

use serde_saphyr::Spanned;

use crate::spec::error::{At, SpecError, invalid};

/// Default minimum kidnap distance when a kidnapped task names none, metres.
pub const DEFAULT_MIN_KIDNAP_DISTANCE_M: f64 = 3.0;

/// The source location of a spanned value.
pub(super) fn at<T>(s: &Spanned<T>) -> At {
    s.referenced.into()
}

/// True for a name usable as a path component and run key.
pub fn is_valid_label(s: &str) -> bool {
    !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-.[]=,".contains(c))
        && s != "."
        && s != ".."
}

/// `v` must be finite and > 0.
pub(super) fn positive(file: &str, a: At, field: &str, v: f64) -> Result<(), SpecError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(file, a, field, "a finite value > 0", v.to_string()))
    }
}

/// `r` must be a finite `[x0, y0, x1, y1]` with x1 > x0 and y1 > y0.
pub(super) fn rect_ok(file: &str, field: &str, r: [f64; 4]) -> Result<(), SpecError> {
    if r.iter().all(|v| v.is_finite()) && r[2] > r[0] && r[3] > r[1] {
        Ok(())
    } else {
        Err(invalid(
            file,
            At::default(),
            field,
            "[x0, y0, x1, y1] with x1 > x0 and y1 > y0",
            format!("{r:?}"),
        ))
    }
}
