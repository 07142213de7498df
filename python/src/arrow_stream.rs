//! Arrow data to Python through the Arrow PyCapsule interface: a record batch as an
//! `ArrowArrayStream` in a capsule named `arrow_array_stream`, which `pyarrow.table()`,
//! polars or DuckDB import without copying the buffers.

use arrow_array::ffi_stream::FFI_ArrowArrayStream;
use arrow_array::{RecordBatch, RecordBatchIterator};
use pyo3::prelude::*;
use pyo3::types::PyCapsule;
use std::ffi::CString;

/// A capsule holding a stream over `batch` (its buffers shared, not copied). The consumer
/// moves the stream out and leaves it released; a capsule never consumed releases it when
/// Python frees the capsule.
pub fn capsule<'py>(py: Python<'py>, batch: &RecordBatch) -> PyResult<Bound<'py, PyCapsule>> {
    let reader = RecordBatchIterator::new([Ok(batch.clone())], batch.schema());
    let stream = FFI_ArrowArrayStream::new(Box::new(reader));
    let name = CString::new("arrow_array_stream")?;
    PyCapsule::new(py, stream, Some(name))
}
