"""Words that carry no meaning for the rule reader: read past, and kept out of ``unparsed``
(a table of ``lexicon``, kept apart for its size)."""

FILLER: frozenset[str] = frozenset(
    """the a an of in at on to into onto for with please pls plz kindly now area areas region
    regions zone zones part parts section sections field map grid this that these those it its
    is are be being been was were will would could can you your i we me us our my let's want
    need needs like should must make sure okay ok hey hi drone uav aav copter quadcopter
    cells there here as well so way same time by from up over through across mission
    task tasks job thanks thank also too ever again entire whole full all both any each every
    whilst meanwhile sector sectors block blocks square squares portion portions bit piece
    yourself try attempt continue keep stay remain remains stays nicely properly thing things
    everything's area's fully completely entirely totally certainly definitely absolutely
    have has had does did use using along them they strip strips band bands stripe lane swath
    stretch patch might may maybe perhaps think guess probably worth look looks today
    covers spans occupies runs lies sits let wise anywhere crosses passes enters overflies
    standard normal regular usual default basic ordinary routine plain total overall good nice sir madam
    morning afternoon evening guys team folks much give enough airspace it's that's we'll i'll you'll we're i'm they're yesterday earlier tomorrow
    """.split()
)
