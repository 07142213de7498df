//! The dispersion records as one Arrow record batch, built from the outcomes' fields as the
//! record files write them (the core's `records::cells`), with the Parquet file's column
//! types, nullability and key-value metadata, so that pyarrow reads both as equal tables.

use arrow_array::builder::{BooleanBuilder, Float64Builder, Int64Builder, StringBuilder};
use arrow_array::{ArrayRef, RecordBatch};
use arrow_schema::{ArrowError, DataType, Field, Schema};
use std::sync::Arc;
use tumble_core::dispersion::Outcome;
use tumble_core::dispersion::records::{Cell, Meta, cells, column_names};

enum Column {
    Index(Int64Builder),
    Number(Float64Builder),
    Text(StringBuilder),
    Flag(BooleanBuilder),
}

impl Column {
    /// A column for the kind of `cell`; only `sample` may not be null, as in the file.
    fn for_cell(cell: Cell<'_>) -> (Self, DataType, bool) {
        match cell {
            Cell::Index(_) => (Column::Index(Int64Builder::new()), DataType::Int64, false),
            Cell::Number(_) => (
                Column::Number(Float64Builder::new()),
                DataType::Float64,
                true,
            ),
            Cell::Text(_) => (Column::Text(StringBuilder::new()), DataType::Utf8, true),
            Cell::Flag(_) => (Column::Flag(BooleanBuilder::new()), DataType::Boolean, true),
        }
    }

    fn finish(&mut self) -> ArrayRef {
        match self {
            Column::Index(b) => Arc::new(b.finish()),
            Column::Number(b) => Arc::new(b.finish()),
            Column::Text(b) => Arc::new(b.finish()),
            Column::Flag(b) => Arc::new(b.finish()),
        }
    }
}

/// The records of a run, column by column, as samples arrive in order.
pub struct Records {
    schema: Arc<Schema>,
    columns: Vec<Column>,
}

impl Records {
    pub fn new(meta: &Meta) -> Self {
        // An outcome with every result empty: what `cells` gives for it names each column's kind.
        let template = Outcome::empty(0, vec![None; meta.keys.len()]);
        let (columns, fields): (Vec<Column>, Vec<Field>) = column_names(&meta.keys)
            .into_iter()
            .zip(cells(&template))
            .map(|(name, cell)| {
                let (column, kind, nullable) = Column::for_cell(cell);
                (column, Field::new(name, kind, nullable))
            })
            .unzip();
        let schema = Schema::new(fields).with_metadata(meta.pairs().into_iter().collect());
        Self {
            schema: Arc::new(schema),
            columns,
        }
    }

    pub fn add(&mut self, batch: &[Outcome]) -> Result<(), ArrowError> {
        for o in batch {
            for (column, cell) in self.columns.iter_mut().zip(cells(o)) {
                match (column, cell) {
                    (Column::Index(b), Cell::Index(x)) => b.append_value(x as i64),
                    (Column::Number(b), Cell::Number(x)) => b.append_option(x),
                    (Column::Text(b), Cell::Text(x)) => b.append_option(x),
                    (Column::Flag(b), Cell::Flag(x)) => b.append_option(x),
                    _ => {
                        return Err(ArrowError::SchemaError(
                            "a record does not fit its columns".into(),
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    pub fn finish(mut self) -> Result<RecordBatch, ArrowError> {
        let arrays = self.columns.iter_mut().map(Column::finish).collect();
        RecordBatch::try_new(self.schema, arrays)
    }
}
