//! Compiles the protobuf schemas in `proto/` for the MCAP log (`src/log`).
//!
//! There is no `protoc` on the build machines, so the schemas are parsed by protox (a pure-Rust
//! protobuf compiler) into a `FileDescriptorSet`, and prost-build generates Rust types from that
//! set. The same set, including the imported `google/protobuf/timestamp.proto` and `duration.proto`, is written to
//! `$OUT_DIR/helidyn_descriptors.bin` without source info (comments), to be embedded in the
//! binary: each MCAP schema record must carry a binary `FileDescriptorSet` that holds the
//! message's file and all its imports (MCAP spec, "Well-known schema encodings: protobuf"), so
//! that viewers decode the log with no `.proto` files of their own.

use std::{env, fs, path::PathBuf};

const PROTO_ROOT: &str = "proto";
const PROTO_FILES: &[&str] = &[
    "helidyn/State.proto",
    "helidyn/Derived.proto",
    "helidyn/Controls.proto",
    "foxglove/Vector3.proto",
    "foxglove/Quaternion.proto",
    "foxglove/FrameTransform.proto",
    "foxglove/Log.proto",
    "foxglove/Color.proto",
    "foxglove/Point3.proto",
    "foxglove/Pose.proto",
    "foxglove/KeyValuePair.proto",
    "foxglove/ArrowPrimitive.proto",
    "foxglove/CubePrimitive.proto",
    "foxglove/SpherePrimitive.proto",
    "foxglove/CylinderPrimitive.proto",
    "foxglove/LinePrimitive.proto",
    "foxglove/TriangleListPrimitive.proto",
    "foxglove/TextPrimitive.proto",
    "foxglove/ModelPrimitive.proto",
    "foxglove/SceneEntity.proto",
    "foxglove/SceneEntityDeletion.proto",
    "foxglove/SceneUpdate.proto",
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("cargo:rerun-if-changed={PROTO_ROOT}");
    for file in PROTO_FILES {
        println!("cargo:rerun-if-changed={PROTO_ROOT}/{file}");
    }

    let mut compiler = protox::Compiler::new([PROTO_ROOT])?;
    compiler.include_imports(true).open_files(PROTO_FILES)?;

    // Embedded copy: no source info, to keep every schema record small.
    compiler.include_source_info(false);
    let out_dir = PathBuf::from(env::var("OUT_DIR")?);
    fs::write(
        out_dir.join("helidyn_descriptors.bin"),
        compiler.encode_file_descriptor_set(),
    )?;

    // Code-generation copy: with source info, so the `.proto` comments become the generated
    // types' doc comments.
    compiler.include_source_info(true);
    let descriptors = compiler.file_descriptor_set();

    prost_build::Config::new()
        // `prost::Name` gives each generated type its full protobuf name, which the writer uses
        // as the MCAP schema name.
        .enable_type_names()
        .compile_fds(descriptors)?;
    Ok(())
}
