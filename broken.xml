<dataset>
  <instances>
    <instance>
  </instances>
</dataset>
