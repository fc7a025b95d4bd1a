"""The expert feature editor (Etemad 2014, 7.4-7.5): a local web page on which animators
turn a neutral walk into themed walks by adding up to three Gaussian RBFs per DOF, in
sessions of a practice task and six themes; and the aggregation of their saved sets
(Eq. 7.5) into ranked feature sets, Table 7.4 and Fig. 7.8. See docs/editor.md."""
