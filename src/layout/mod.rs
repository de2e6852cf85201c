//! Layout in texels: box constraints flow down, sizes flow up, parents place
//! children. Results are cached per widget by constraints, so a pass only
//! re-runs widgets that asked (and their ancestors).

mod constraints;

pub use constraints::{BoxConstraints, Insets};
