// The FMI logger is variadic, which stable Rust cannot define: a C shim formats the message
// with vsnprintf and hands it to Rust.
fn main() {
    println!("cargo:rerun-if-changed=src/logger.c");
    cc::Build::new()
        .file("src/logger.c")
        .warnings(true)
        .compile("fmi_master_logger");
}
