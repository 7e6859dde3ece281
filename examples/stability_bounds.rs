//! Prints each method's stability bound on the imaginary axis.
use granulab::numerics::ode::{Method, imaginary_axis_bound};
fn main() {
    for m in Method::ALL {
        println!("{:18} {:?}", m.name(), imaginary_axis_bound(m));
    }
}
