//! The scalar Real outputs ([`StructureOutput`]).

fmi2_slave::outputs! {
    /// The scalar Real outputs, in value-reference order from 1000 (the typed diagnostics the
    /// master records: [`StructureOutput::ALL`] is the one name table).
    pub enum StructureOutput {
        /// normal velocity of interface node 1 (axis / north pole), positive into the fluid
        VnNorth,
        /// normal displacement of interface node 1, preload included
        UnNorth,
        /// normal velocity of the last interface node (south pole / wall edge)
        VnSouth,
        /// normal displacement of the last interface node
        UnSouth,
        /// strain energy of the whole body (2 pi x per radian)
        StrainEnergy,
        /// kinetic energy of the whole body
        KineticEnergy,
        /// always 0: the implicit Newmark integrator has no step preference
        DtNext,
        /// static preload displacement of node 1 under p_inf
        UnPreloadNorth,
    }
}
