//! Integration tests of the `report` stage.

mod output_atomic;
mod plot_gallery;
mod plot_svg;
mod results_stream;
