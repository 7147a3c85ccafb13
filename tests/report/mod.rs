//! Integration tests of the `report` stage.

mod dof_figure;
mod output_atomic;
mod plot_gallery;
mod plot_svg;
mod results_stream;
