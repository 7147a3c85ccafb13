fn main() {
    println!("floatbridge: CLI under construction");
}
