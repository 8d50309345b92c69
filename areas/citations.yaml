# Citation codes of the legends of figures 36, 37 and 39 (Iberall 1987, chapter VI), and
# the few references that the chapter's text cites for a connection without a legend code.
# The dissertation's scanned text has no bibliography, so each reference is given as the legend gives it.
citations:
  A64: {authors: "Akert", year: 1964, source: "figure 39 legend"}
  A71: {authors: "Astruc", year: 1971, source: "figure 39 legend"}
  APA83: {authors: "Avendaño, Price and Amaral", year: 1983, source: "figure 39 legend"}
  B77: {authors: "Bayledier", year: 1977, source: "figure 39 legend"}
  BB75: {authors: "Bos and Benevento", year: 1975, source: "figure 39 legend"}
  BMC79: {authors: "Bowker, Murray and Coulter", year: 1979, source: "figure 37 and 39 legend"}
  CK76: {authors: "Catsman-Berrevoets and Kuypers", year: 1976, source: "figure 39 legend"}
  CKL79: {authors: "Catsman-Berrevoets, Kuypers and Lemon", year: 1979, source: "figure 39 legend"}
  CNK76: {authors: "Carpenter, Nakano and Kim", year: 1976, source: "figure 39 legend"}
  CP76: {authors: "Chavis and Pandya", year: 1976, source: "figure 37 legend"}
  F85: {authors: "Fries", year: 1985, source: "figure 39 legend"}
  FJ81: {authors: "Friedman and Jones", year: 1981, source: "figure 39 legend"}
  HGR78: {authors: "Humphrey, Gold and Reed", year: 1978, source: "figure 39 legend"}
  HK74: {authors: "Haaxma and Kuypers", year: 1974, source: "figure 37 legend"}
  HR76: {authors: "Humphrey and Rietz", year: 1976, source: "figure 39 legend"}
  J75: {authors: "Jones", year: 1975, source: "figure 39 legend"}
  J81: {authors: "Jones", year: 1981, source: "figure 39 legend"}
  JCBP77: {authors: "Jones, Coulter, Burton and Porter", year: 1977, source: "figure 39 legend"}
  JCH78: {authors: "Jones, Coulter and Hendry", year: 1978, source: "figure 37 and 39 legend"}
  JP69: {authors: "Jones and Powell", year: 1969, source: "figure 37 legend"}
  JP70: {authors: "Jones and Powell", year: 1970, source: "figure 37 and 39 legend"}
  JW77: {authors: "Jones and Wise", year: 1977, source: "figure 37 legend"}
  K75: {authors: "Kalil", year: 1975, source: "figure 39 legend"}
  K78: {authors: "Kunzle", year: 1978, source: "figure 37 and 39 legend"}
  KC73: {authors: "Kuo and Carpenter", year: 1973, source: "figure 39 legend"}
  KL67: {authors: "Kuypers and Lawrence", year: 1967, source: "figure 37 and 39 legend"}
  LB79: {authors: "Lemon and Burg", year: 1979, source: "figure 39 legend"}
  MS79: {authors: "Muakkassa and Strick", year: 1979, source: "figure 37 legend"}
  PK69: {authors: "Pandya and Kuypers", year: 1969, source: "figure 37 legend"}
  PV71: {authors: "Pandya and Vignolo", year: 1971, source: "figure 37 legend"}
  SK78: {authors: "Strick and Kim", year: 1978, source: "figure 37 legend"}
  SS84: {authors: "Schell and Strick", year: 1984, source: "figure 37 and 39 legend"}
  TJ79: {authors: "Thach and Jones", year: 1979, source: "figure 39 legend"}
  VP78: {authors: "Vogt and Pandya", year: 1978, source: "figure 37 legend"}
  W83: {authors: "Wiesendanger", year: 1983, source: "figure 39 legend"}
  WSK73: {authors: "Wiesendanger, Seguin and Kunzle", year: 1973, source: "figure 37 and 39 legend"}
  WW84: {authors: "Wiesendanger and Wiesendanger", year: 1984, source: "figure 37 legend"}
  ZSA78: {authors: "Zarzecki, Strick and Asanuma", year: 1978, source: "figure 37 legend"}
  RD61: {authors: "Russell and de Myer", year: 1961, source: "chapter VI text (no legend code; code assigned here)"}
  S85: {authors: "Strick", year: 1985, source: "chapter VI text (no legend code; code assigned here)"}
  WEA79: {authors: "Wiesendanger et al.", year: 1979, source: "chapter VI text (no legend code; code assigned here)"}
  PP64: {authors: "Phillips and Porter", year: 1964, source: "chapter VI text (no legend code; code assigned here)"}
