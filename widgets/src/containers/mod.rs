//! Layout containers. They only arrange children; none accepts the pointer
//! (except a blocking [`Frame`]).

mod flex;
mod grid;
mod padding;
mod sized_box;
mod stack;

pub use flex::{Column, CrossAxisAlignment, MainAxisAlignment, Row};
pub use grid::Grid;
pub use padding::{Frame, FramePointer, Overflow, Padding};
pub use sized_box::SizedBox;
pub use stack::{Alignment, Stack, StackSizing};
