//! Garments made the way real ones are: flat 2D panels ([`pattern`]), triangulated and sewn
//! along their seams into one mesh. Every vertex keeps its 2D pattern coordinates in each panel
//! it belongs to (two for seam vertices); these are the pixel space of the network (Fig. 2).

pub mod pattern;
pub mod sew;
pub mod tshirt;

pub use pattern::{Opening, PanelOutline, Segment, SegmentKind};
pub use sew::{sew_panels, Garment, PanelInfo};
pub use tshirt::{tshirt, TShirtParams, TShirtPreset};
